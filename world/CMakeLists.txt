# The world models of issue 14 (docs/world.md): obstacles, wind, sensing.
# Bullet's double-precision build stays PRIVATE, as in engine/: no world/
# header that other modules include holds a Bullet type
# (world/bullet_obstacles.hpp is private to world/ and, later, engine/).
pkg_check_modules(WORLD_BULLET REQUIRED IMPORTED_TARGET bullet-float64)

add_library(skyherd_world STATIC
  obstacles.cpp bullet_obstacles.cpp obstacle_probe.cpp wind.cpp sensing.cpp
  scenario_obstacles.cpp)
target_link_libraries(skyherd_world PUBLIC skyherd_core PRIVATE PkgConfig::WORLD_BULLET)
# As agents/: sqrt without errno (never of a negative here) and no FP traps
# (none are enabled), so sqrt is inlined and sin/cos fused; neither changes a
# computed value, and -ffp-contract=off still holds.
target_compile_options(skyherd_world PRIVATE -fno-math-errno -fno-trapping-math)
