find_package(GTest REQUIRED)
find_package(CLI11 REQUIRED)  # test_audit.cpp drives the audit subcommand through CLI::App
include(GoogleTest)

# One test executable; every tests/test_*.cpp is part of it.
file(GLOB SKYHERD_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(skyherd_tests ${SKYHERD_TEST_SOURCES})
target_link_libraries(skyherd_tests PRIVATE skyherd_app_lib skyherd_world CLI11::CLI11 GTest::gtest_main Threads::Threads)
target_compile_definitions(skyherd_tests PRIVATE
  SKYHERD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKYHERD_BINARY="$<TARGET_FILE:skyherd>")
add_dependencies(skyherd_tests skyherd)
gtest_discover_tests(skyherd_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
