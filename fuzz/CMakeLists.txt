# Fuzz targets (docs/fuzzing.md). Two ways to build each target's source:
# - SKYHERD_FUZZ=ON (clang): libFuzzer targets, run by scripts/fuzz.sh. The
#   whole project is compiled with -fsanitize=fuzzer-no-link,address,undefined
#   (top-level CMakeLists.txt); each target links libFuzzer's main.
# - otherwise: replay_<target>, the same source with fuzz/replay_main.cpp,
#   registered as a test over the committed corpus and the shipped files,
#   so every ctest run (the sanitizer build too) replays them.
set(SKYHERD_FUZZ_TARGETS fuzz_scenario fuzz_sweep fuzz_csv)
foreach(target ${SKYHERD_FUZZ_TARGETS})
  if(SKYHERD_FUZZ)
    set(exe ${target})
    add_executable(${exe} ${target}.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    set(exe replay_${target})
    add_executable(${exe} ${target}.cpp replay_main.cpp)
  endif()
  target_compile_definitions(${exe} PRIVATE SKYHERD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(exe_${target} ${exe})
endforeach()
target_link_libraries(${exe_fuzz_scenario} PRIVATE skyherd_scenarios)
target_link_libraries(${exe_fuzz_sweep} PRIVATE skyherd_scenarios)
target_link_libraries(${exe_fuzz_csv} PRIVATE skyherd_audit skyherd_render)

if(NOT SKYHERD_FUZZ)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
  file(GLOB shipped_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
  file(GLOB shipped_sweeps CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/sweeps/*.yaml)
  add_test(NAME FuzzReplay.scenario COMMAND replay_fuzz_scenario ${corpus}/fuzz_scenario ${shipped_scenarios})
  add_test(NAME FuzzReplay.sweep COMMAND replay_fuzz_sweep ${corpus}/fuzz_sweep ${shipped_sweeps})
  add_test(NAME FuzzReplay.csv COMMAND replay_fuzz_csv ${corpus}/fuzz_csv)
endif()
