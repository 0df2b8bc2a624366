# Scenarios: the schema, the strict YAML loader and writer, and the initial
# placement. yaml-cpp stays private: no public header includes it.
find_package(yaml-cpp REQUIRED)

add_library(skyherd_scenarios STATIC
  schema.cpp
  locations.cpp
  yaml_read.cpp
  yaml_loader.cpp
  yaml_writer.cpp
  checks.cpp
  controller_keys.cpp
  placement.cpp
  sweep_io.cpp
  yaml_tree.cpp)
target_link_libraries(skyherd_scenarios PUBLIC skyherd_core PRIVATE skyherd_world yaml-cpp)
