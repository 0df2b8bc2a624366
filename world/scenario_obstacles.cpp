#include "world/scenario_obstacles.hpp"

namespace skyherd {

std::shared_ptr<const ObstacleSet> scenario_obstacle_set(const Scenario& s, double index_radius_m) {
  if (s.obstacles.empty()) return nullptr;
  return std::make_shared<const ObstacleSet>(s.obstacles, index_radius_m);
}

}  // namespace skyherd
