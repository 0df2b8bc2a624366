#pragma once
// The scenario's obstacles as an ObstacleSet, built the one way every
// consumer (the sheep model, the engine, the dwa navigator, the audit) uses:
// each builds its own copy once per run, with the index radius its queries
// need (docs/world.md, "Index"), from the same specs.
#include <memory>

#include "core/scenario.hpp"
#include "world/obstacles.hpp"

namespace skyherd {

// Null when the scenario has no obstacles (every consumer then skips its
// obstacle work, so results keep their bytes). The specs were checked at
// load; an invalid one throws std::invalid_argument (ObstacleSet).
std::shared_ptr<const ObstacleSet> scenario_obstacle_set(const Scenario& s, double index_radius_m);

}  // namespace skyherd
