# docs/results.md's 20 random layouts as a batch: the paper's navigator and
# the Strömbom heuristic on scenarios/random_dispersed.yaml with the scenario
# seeds 1..20, exactly as `skyherd run --seed S` (listed seeds are used as
# given, not derived), 40 runs.
#   skyherd batch sweeps/results_seeds.yaml --out runs/results_seeds -j 2
name: results_seeds
base: ../scenarios/random_dispersed.yaml
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
axes:
  navigator.type: [dwa, strombom]
