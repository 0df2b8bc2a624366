#pragma once
// One static obstacle as the scenario writes it (`obstacles:`, issue 14;
// docs/world.md): plain data, shared by the scenario (core/scenario.hpp) and
// the geometry that compiles it (world/obstacles.hpp). Lengths in m, angles
// in deg. Only the fields of its kind are read.
#include <string>

#include "core/vec.hpp"

namespace skyherd {

enum class ObstacleKind { Box, Cylinder, Sphere };

struct ObstacleSpec {
  std::string name;                    // for events.csv; empty: "obstacle<k>"
  ObstacleKind kind = ObstacleKind::Box;
  Vec3 center_m = Vec3::Zero();        // box, sphere: centre; cylinder: centre of its base disc
  Vec3 half_extents_m = Vec3::Zero();  // box: half sizes along its own x, y, z (> 0)
  double yaw_deg = 0;                  // box: turn about the vertical, from +x towards +y
  double radius_m = 0;                 // cylinder, sphere (> 0)
  double height_m = 0;                 // cylinder: from its base upwards (> 0)
};

}  // namespace skyherd
