# Off-screen rendering: scene building (no GL), the OSMesa back end, frame
# sinks (PNG via libpng, MP4 via an ffmpeg process) and the gnuplot figures.
# OSMesa and libpng stay private: no public header includes them. Link only
# PkgConfig::OSMESA for GL (libGL/glvnd before it sends every call nowhere).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)

add_library(skyherd_render STATIC
  render_settings.cpp
  frame_data.cpp
  run_reader.cpp
  scene.cpp
  font.cpp
  backend.cpp
  osmesa_backend.cpp
  png_writer.cpp
  frame_sink.cpp
  run_renderer.cpp
  plots.cpp)
target_link_libraries(skyherd_render
  PUBLIC skyherd_core
  PRIVATE PkgConfig::OSMESA PNG::PNG Threads::Threads)
