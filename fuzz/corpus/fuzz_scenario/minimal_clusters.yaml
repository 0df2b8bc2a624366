seed: 7
dt: 0.06
duration: 200
goal:
  position: [0, -100, 40]
  radius: 5
sheep:
  count: 14
  placement:
    type: clusters
    clusters:
      - {center: [0, 60, 30], spread: 4}
      - {center: [40, 20, 25], spread: 4}
navigator:
  type: strombom
  start: [0, 100, 30]
