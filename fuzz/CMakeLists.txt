# libFuzzer targets (docs/fuzzing.md): built with -DSKYHERD_FUZZ=ON and clang,
# run by scripts/fuzz.sh. The whole project is compiled with
# -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt);
# each target links libFuzzer's main.
foreach(target fuzz_scenario fuzz_sweep fuzz_csv)
  add_executable(${target} ${target}.cpp)
  target_compile_definitions(${target} PRIVATE SKYHERD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scenario PRIVATE skyherd_scenarios)
target_link_libraries(fuzz_sweep PRIVATE skyherd_scenarios)
target_link_libraries(fuzz_csv PRIVATE skyherd_audit skyherd_render)
