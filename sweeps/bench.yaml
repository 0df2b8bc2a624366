# The sweep of bench/bench_batch.sh: 12 runs of the dwa navigator (one
# thread each) on random layouts, 40 s of simulated time (~0.4 s of wall
# clock per run on one core).
name: bench
base: ../scenarios/random_dispersed.yaml
seed: 11
seeds: 6
axes:
  sheep.count: [10, 14]
set:
  duration: 40
  navigator.type: dwa
  navigator.threads: 1
