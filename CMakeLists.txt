cmake_minimum_required(VERSION 3.20)
project(skyherd VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SKYHERD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SKYHERD_BUILD_BENCH "Build the benchmarks" ON)
option(SKYHERD_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang; scripts/fuzz.sh)" OFF)
# The sheep model's pair kernel: an AVX2 build of its vector loops besides the
# baseline x86-64 (SSE2) one, chosen at run time where the CPU has AVX2 (same
# bits either way; docs/performance.md). OFF: the baseline loops only.
option(SKYHERD_VECTOR_AVX2 "Pair kernel: add AVX2 loops, chosen at run time" ON)
include(GNUInstallDirs)

# The static libraries also go into shared objects: the Python package's
# extension, the python navigator's bridge, and the plugins and modules
# users build against an installed skyherd. -fno-semantic-interposition
# keeps the inlining of a non-PIC build (no global function of ours is
# interposed), so the code, and every result, is the same.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Same bits on every run and thread count: no fused multiply-add contraction,
# no fast-math anywhere.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(SKYHERD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SKYHERD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SKYHERD_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
add_compile_options(-fno-semantic-interposition)

# The C API of navigator plugins (include/skyherd/navigator_plugin.h), header only.
add_library(skyherd_plugin_api INTERFACE)
target_include_directories(skyherd_plugin_api INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

include(cmake/python.cmake)  # SKYHERD_PYTHON: the Python package and the python navigator's bridge

enable_testing()

add_subdirectory(core)
add_subdirectory(agents)
add_subdirectory(engine)
add_subdirectory(world)
add_subdirectory(audit)
add_subdirectory(controllers)
add_subdirectory(sim)
add_subdirectory(scenarios)
add_subdirectory(recorders)
add_subdirectory(render)
add_subdirectory(apps)
if(SKYHERD_PYTHON)
  add_subdirectory(python)
endif()
# The out-of-tree plugin example, built here too (its tests: the plugin's run
# equals the built-in centroid's); scripts/test_install.sh builds it against
# the installed package.
# skyherd::skyherd: everything to build, run and record a Simulation.
add_library(skyherd_all INTERFACE)
target_link_libraries(skyherd_all INTERFACE skyherd_recorders skyherd_sim skyherd_scenarios)
add_library(skyherd::skyherd ALIAS skyherd_all)
add_library(skyherd::plugin_api ALIAS skyherd_plugin_api)
add_subdirectory(examples/cpp_navigator)
add_subdirectory(tests)
if(SKYHERD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# The fuzz targets: libFuzzer binaries with SKYHERD_FUZZ, else corpus replays
# registered as tests (fuzz/CMakeLists.txt).
add_subdirectory(fuzz)

include(cmake/install.cmake)  # cmake --install: headers, libraries, the CLI, find_package(skyherd)
