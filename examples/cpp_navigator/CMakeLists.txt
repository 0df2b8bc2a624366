# An out-of-tree navigator plugin (docs/plugins.md), built against an
# installed skyherd:
#
#   cmake --install build --prefix /opt/skyherd         # in skyherd's tree
#   cmake -S examples/cpp_navigator -B build-plugin -DCMAKE_PREFIX_PATH=/opt/skyherd
#   cmake --build build-plugin
#   skyherd run examples/cpp_navigator/centroid_plugin.yaml --out runs/plugin
#
# centroid_plugin: the `centroid` baseline through the C entry point
# (skyherd::plugin_api, header only). drive_simulation: a program that
# builds a Simulation itself and records its trajectory (skyherd::skyherd,
# the installed libraries).
cmake_minimum_required(VERSION 3.20)
project(skyherd_cpp_navigator LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

if(NOT TARGET skyherd::plugin_api)  # in skyherd's own tree the targets exist already
  find_package(skyherd REQUIRED)
endif()

add_library(centroid_plugin MODULE centroid_plugin.cpp)
target_link_libraries(centroid_plugin PRIVATE skyherd::plugin_api)
# No fused multiply-add: the same floating-point operations as skyherd's
# built-in centroid, hence the same trajectory bit for bit.
target_compile_options(centroid_plugin PRIVATE -ffp-contract=off)
set_target_properties(centroid_plugin PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)

add_executable(drive_simulation drive_simulation.cpp)
target_link_libraries(drive_simulation PRIVATE skyherd::skyherd)
