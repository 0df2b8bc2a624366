# The paper's flock, navigator and goal (scenarios/paper_dispersed.yaml) with 30 trees
# (vertical cylinders, 45-60 m tall) scattered between the flock and the goal.
# Obstacles are an extension beyond the paper (docs/world.md); every key not written here takes
# its default, the paper's value (docs/scenario_format.md). Layout from
# `python3 scripts/world_obstacles.py forest` (deterministic).
# Run: build/skyherd run scenarios/forest.yaml --out runs/forest

seed: 1
dt: 0.06
duration: 200
goal: {position: [0, -100, 40], radius: 10}
sheep:
  count: 14
  model:
    w_obs: 2.0            # obstacle avoidance weight [m^3/s] (docs/model.md)
  placement:
    type: clusters
    clusters:
      - {center: [-30, 10, 30], spread: 3}
      - {center: [25, 30, 35], spread: 3}
      - {center: [5, -20, 25], spread: 2.5}
      - {center: [30, -15, 40], spread: 2.5}
navigator: {type: dwa, start: [0, 30, 35]}

obstacles:   # 30 trees (scripts/world_obstacles.py forest)
  - {name: tree01, type: cylinder, base: [-27.5, -45.5, 0], radius: 0.92, height: 59.1}
  - {name: tree02, type: cylinder, base: [-16, -68.7, 0], radius: 0.99, height: 54.9}
  - {name: tree03, type: cylinder, base: [-13.8, -46.4, 0], radius: 0.72, height: 56.7}
  - {name: tree04, type: cylinder, base: [-26.7, -70.4, 0], radius: 1.12, height: 50.4}
  - {name: tree05, type: cylinder, base: [3.6, -47.5, 0], radius: 0.53, height: 54.8}
  - {name: tree06, type: cylinder, base: [33.5, -61, 0], radius: 1.19, height: 51.6}
  - {name: tree07, type: cylinder, base: [7.5, -36.6, 0], radius: 0.95, height: 46.7}
  - {name: tree08, type: cylinder, base: [26.2, -55.3, 0], radius: 0.56, height: 51.8}
  - {name: tree09, type: cylinder, base: [-19.7, -40.5, 0], radius: 0.8, height: 46.5}
  - {name: tree10, type: cylinder, base: [22.3, -77.3, 0], radius: 0.62, height: 45.4}
  - {name: tree11, type: cylinder, base: [-1.1, -59.3, 0], radius: 0.88, height: 46.4}
  - {name: tree12, type: cylinder, base: [-1.8, -69.7, 0], radius: 1.09, height: 59.1}
  - {name: tree13, type: cylinder, base: [33.8, -51.5, 0], radius: 0.63, height: 59}
  - {name: tree14, type: cylinder, base: [18.3, -62.8, 0], radius: 0.85, height: 53.9}
  - {name: tree15, type: cylinder, base: [31, -42.6, 0], radius: 0.81, height: 57.6}
  - {name: tree16, type: cylinder, base: [-9.3, -62, 0], radius: 1.17, height: 53.2}
  - {name: tree17, type: cylinder, base: [11, -53, 0], radius: 0.44, height: 51.1}
  - {name: tree18, type: cylinder, base: [-16.4, -57.6, 0], radius: 1.15, height: 58}
  - {name: tree19, type: cylinder, base: [-28.2, -36.9, 0], radius: 0.74, height: 59.7}
  - {name: tree20, type: cylinder, base: [34.8, -69.8, 0], radius: 1.19, height: 58.9}
  - {name: tree21, type: cylinder, base: [-10.8, -33.3, 0], radius: 0.42, height: 47.1}
  - {name: tree22, type: cylinder, base: [-30.1, -59.2, 0], radius: 0.86, height: 56.9}
  - {name: tree23, type: cylinder, base: [-5.4, -46.6, 0], radius: 1.17, height: 51.3}
  - {name: tree24, type: cylinder, base: [-21, -80.4, 0], radius: 1.09, height: 52.1}
  - {name: tree25, type: cylinder, base: [14.3, -72.5, 0], radius: 0.7, height: 55.4}
  - {name: tree26, type: cylinder, base: [6.6, -76.2, 0], radius: 1.02, height: 51.6}
  - {name: tree27, type: cylinder, base: [18.9, -42.3, 0], radius: 0.46, height: 57.3}
  - {name: tree28, type: cylinder, base: [-19.6, -31.8, 0], radius: 0.58, height: 57.1}
  - {name: tree29, type: cylinder, base: [0.2, -32.8, 0], radius: 0.76, height: 48.6}
  - {name: tree30, type: cylinder, base: [31.2, -33.2, 0], radius: 0.97, height: 51.8}
