# The paper's layout (scenarios/paper_dispersed.yaml's) herded by the C++
# plugin of this folder, the `centroid` baseline through the plugin C API.
# Build the plugin first (CMakeLists.txt), then:
#   skyherd run examples/cpp_navigator/centroid_plugin.yaml --out runs/centroid_plugin
# The path is relative to this file; here, the plugin built in build-plugin/.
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
  type: plugin
  start: [0, 100, 30]
  plugin:
    path: ../../build-plugin/centroid_plugin.so
    params: {standoff: 10.0, hold_distance: 6.0, tracking_gain: 0.5}
