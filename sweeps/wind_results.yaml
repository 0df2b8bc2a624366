# docs/results.md, "Wind": the paper scenario with the paper's navigator and
# the four baselines under a steady crosswind (+x, across the flock's way to
# the goal) of 0, 2, 4 and 6 m/s, with the low-altitude Dryden turbulence on
# (MIL-F-8785C, light: W20 = 15 kt). 10 seeds per cell, the same seeds in every
# cell (common_seeds: a paired comparison), 200 runs.
#   skyherd batch sweeps/wind_results.yaml --out runs/wind -j 1
#   python3 scripts/world_results.py runs/wind wind.mean
name: wind_results
base: ../scenarios/paper_dispersed.yaml
seeds: 10
axes:
  wind.mean: [[0, 0, 0], [2, 0, 0], [4, 0, 0], [6, 0, 0]]
  navigator.type: [dwa, strombom, centroid, farthest, outmost]
set:
  wind.turbulence: true
common_seeds: [wind.mean, navigator.type]
