# docs/results.md, "Wind", the same without turbulence: the steady crosswind
# alone (+x) of 0, 2, 4 and 6 m/s, to tell the mean's effect from the
# turbulence's. 10 seeds per cell, the same seeds in every cell, 200 runs.
#   skyherd batch sweeps/wind_mean_results.yaml --out runs/wind_mean -j 1
#   python3 scripts/world_results.py runs/wind_mean wind.mean
name: wind_mean_results
base: ../scenarios/paper_dispersed.yaml
seeds: 10
axes:
  wind.mean: [[0, 0, 0], [2, 0, 0], [4, 0, 0], [6, 0, 0]]
  navigator.type: [dwa, strombom, centroid, farthest, outmost]
common_seeds: [wind.mean, navigator.type]
