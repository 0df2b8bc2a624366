# The paper's layout herded by the numpy port of the `centroid` baseline
# (centroid_port.py, beside this file), through navigator.type python:
#   skyherd run examples/python/centroid_port.yaml --out runs/centroid_port
# Its trajectory.csv equals that of --set navigator.type=centroid bit for bit.
seed: 1
dt: 0.06
duration: 200
goal:
  position: [0, -100, 40]
  radius: 10
sheep:
  count: 14
  placement:
    type: clusters
    clusters:
      - {center: [-30, 10, 30], spread: 3}
      - {center: [25, 30, 35], spread: 3}
      - {center: [5, -20, 25], spread: 2.5}
      - {center: [30, -15, 40], spread: 2.5}
navigator:
  type: python
  start: [0, 100, 30]
  python:
    module: centroid_port.py      # relative to this file
    class: CentroidPort
    params: {standoff: 10.0, hold_distance: 6.0, tracking_gain: 0.5}
