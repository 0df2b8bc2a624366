seed: 7
dt: 0.06
duration: 2
goal: {position: [0, -100, 40], radius: 5}
sheep:
  count: 2
  placement:
    type: explicit
    positions: [[0, 0, 10], [5, 0, 10]]
navigator: {type: idle, start: [0, 50, 10]}
render:
  camera: fixed
  width: 640
  height: 360
  orbit: {center: &c [0, -50, 20], radius: 33, height: -5, period: 0.1}
  fixed: {position: *c, look_at: [4.5, -5, 6]}
