find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

# Everything but main(): linked by the CLI, the tests and the benchmarks.
add_library(skyherd_app_lib STATIC
  simulation.cpp runner.cpp run_dir.cpp trajectory_writer.cpp event_log.cpp
  navigator_log.cpp batch.cpp batch_report.cpp batch_command.cpp merge.cpp audit_command.cpp)
target_link_libraries(skyherd_app_lib PUBLIC
  skyherd_audit skyherd_controllers skyherd_engine skyherd_scenarios skyherd_agents skyherd_core
  nlohmann_json::nlohmann_json)

add_executable(skyherd main.cpp)
target_link_libraries(skyherd PRIVATE skyherd_app_lib CLI11::CLI11)
# The README promises the executable at build/skyherd.
set_target_properties(skyherd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
