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

# Interim wiring, until apps/CMakeLists.txt has it (see docs/render.md,
# "Wiring"): at the end of the top-level directory, add
# apps/render_command.cpp to skyherd_app_lib and link skyherd_render, unless
# that is already done. Delete this block once the lead wires it.
function(skyherd_render_interim_wiring)
  if(NOT TARGET skyherd_app_lib)
    return()
  endif()
  get_target_property(_srcs skyherd_app_lib SOURCES)
  if(NOT "${_srcs}" MATCHES "render_command\\.cpp")
    target_sources(skyherd_app_lib PRIVATE ${PROJECT_SOURCE_DIR}/apps/render_command.cpp)
  endif()
  get_target_property(_libs skyherd_app_lib LINK_LIBRARIES)
  if(NOT "${_libs}" MATCHES "skyherd_render")
    target_link_libraries(skyherd_app_lib PUBLIC skyherd_render)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL skyherd_render_interim_wiring)
