find_package(benchmark REQUIRED)
# One benchmark executable; every bench/bench_*.cpp is part of it.
file(GLOB SKYHERD_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(skyherd_bench ${SKYHERD_BENCH_SOURCES})
target_link_libraries(skyherd_bench PRIVATE skyherd_app_lib skyherd_world benchmark::benchmark_main)
target_compile_definitions(skyherd_bench PRIVATE SKYHERD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
