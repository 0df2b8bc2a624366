# A small sweep that finishes in seconds: two controllers x two flock sizes x
# three seeds, 20 s of simulated time each (12 runs).
#   skyherd batch sweeps/smoke.yaml --out /tmp/smoke -j 2
name: smoke
base: ../scenarios/random_dispersed.yaml
seed: 7
seeds: 3
axes:
  navigator.type: [dwa, strombom]
  sheep.count: [5, 14]
set:                    # the same overrides for every run
  duration: 20
