base: ../scenarios/random_dispersed.yaml
seeds: 2
axes:
  sheep.count: [5, 14]
  sheep.placement.random.spread_max: ["5", 6.5]
set:
  duration: 1
  sheep.placement.random.spread_min: 4
