# The paper's flock, navigator and goal (scenarios/paper_dispersed.yaml) with a street
# canyon between them: six buildings (boxes) along a 16 m wide street, one building turned by
# 20 deg at its exit, two street poles (cylinders) and a tethered balloon (sphere).
# Obstacles are an extension beyond the paper (docs/world.md); every key not written here takes
# its default, the paper's value (docs/scenario_format.md). Layout from
# `python3 scripts/world_obstacles.py urban` (deterministic).
# Run: build/skyherd run scenarios/urban.yaml --out runs/urban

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

obstacles:   # street canyon (scripts/world_obstacles.py urban)
  - {name: block_w1, type: box, center: [-18, -35, 30], half_extents: [10, 8, 30], yaw: 0}
  - {name: block_w2, type: box, center: [-18, -55, 25], half_extents: [10, 8, 25], yaw: 0}
  - {name: block_w3, type: box, center: [-18, -75, 35], half_extents: [10, 8, 35], yaw: 0}
  - {name: block_e1, type: box, center: [18, -35, 27.5], half_extents: [10, 8, 27.5], yaw: 0}
  - {name: block_e2, type: box, center: [18, -55, 32.5], half_extents: [10, 8, 32.5], yaw: 0}
  - {name: block_e3, type: box, center: [18, -75, 25], half_extents: [10, 8, 25], yaw: 0}
  - {name: block_w4, type: box, center: [-24, -92, 30], half_extents: [8, 5, 30], yaw: 20}
  - {name: pole_w, type: cylinder, base: [-6, -45, 0], radius: 0.3, height: 42}
  - {name: pole_e, type: cylinder, base: [6, -65, 0], radius: 0.3, height: 42}
  - {name: balloon, type: sphere, center: [0, -55, 34], radius: 2}
