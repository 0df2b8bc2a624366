# docs/results.md's obstacle table (urban): the paper's navigator and the four baselines on
# scenarios/urban.yaml with the scenario seeds 1..20 (the sheep's places within the paper's
# four clusters), paired across navigators, 100 runs. Made with sweeps/forest.yaml by
#   scripts/obstacle_results.sh runs/obstacles
name: urban
base: ../scenarios/urban.yaml
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
common_seeds: [navigator.type]
axes:
  navigator.type: [dwa, strombom, centroid, farthest, outmost]
