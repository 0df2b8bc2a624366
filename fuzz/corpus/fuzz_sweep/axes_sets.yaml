name: fuzz
base: ../scenarios/paper_dispersed.yaml
seed: 7
seeds: [1, 2, 18446744073709551615]
axes:
  navigator.type: [dwa, strombom]
  sheep.limits: [{v_max_hor: 2}, &l {v_max_up: 1}]
  goal.position: [[0, -100, 40], [0, -50, 30]]
set: {duration: 0.6, navigator.limits: *l}
common_seeds: [navigator.type]
trajectories: true
wall_limit_s: 60
