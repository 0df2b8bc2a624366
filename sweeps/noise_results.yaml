# docs/results.md, "Position noise": the paper scenario with the paper's
# navigator and the four baselines when every observation of a position (the
# navigator's of the sheep, each sheep's of the others and of the navigator)
# has Gaussian noise of standard deviation 0, 0.5, 1 and 2 m per axis.
# 10 seeds per cell, the same seeds in every cell, 200 runs.
#   skyherd batch sweeps/noise_results.yaml --out runs/noise -j 1
#   python3 scripts/world_results.py runs/noise sensing
name: noise_results
base: ../scenarios/paper_dispersed.yaml
seeds: 10
axes:
  sensing:
    - {navigator: {position_noise: 0}, sheep: {position_noise: 0}}
    - {navigator: {position_noise: 0.5}, sheep: {position_noise: 0.5}}
    - {navigator: {position_noise: 1}, sheep: {position_noise: 1}}
    - {navigator: {position_noise: 2}, sheep: {position_noise: 2}}
  navigator.type: [dwa, strombom, centroid, farthest, outmost]
common_seeds: [sensing, navigator.type]
