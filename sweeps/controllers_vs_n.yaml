# The comparison of issue 6: every navigator against the flock size N on the
# random four-cluster layout, 20 seeds each (5 x 5 x 20 = 500 runs).
#   skyherd batch sweeps/controllers_vs_n.yaml --out results/controllers_vs_n -j 2
# docs/batch.md describes every key.
name: controllers_vs_n
base: ../scenarios/random_dispersed.yaml   # relative to this file
seed: 1                 # sweep seed: each run's seed is derived from it and the run's key
seeds: 20               # 20 reps per cell (or a list of scenario seeds: [1, 2, 3])
axes:                   # scenario key path: list of values; the runs are the Cartesian product
  navigator.type: [dwa, strombom, centroid, farthest, outmost]
  sheep.count: [5, 14, 30, 50, 100]
set:
  # The base's cluster spreads (2-3.5 m) cannot hold 50 or 100 sheep 2 m apart
  # in four clusters; 4-5.5 m can (checked for these 20 seeds).
  sheep.placement.random.spread_min: 4.0
  sheep.placement.random.spread_max: 5.5
common_seeds: [navigator.type]   # the controllers of a cell see the same layouts (paired comparison)
trajectories: false     # keep only summaries (and events) of each run
wall_limit_s: 1800      # a run still going after 30 min of wall clock is stopped and recorded as failed
