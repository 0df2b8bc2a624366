add_library(skyherd_core STATIC scenario.cpp rng.cpp spatial_grid.cpp number_format.cpp step_clock.cpp
  file_io.cpp)
target_include_directories(skyherd_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skyherd_core PUBLIC Eigen3::Eigen)
