#pragma once
// Everything of one run that changes from step to step, named in one place
// (with the memories of the sheep model and the navigator, which their own
// objects keep: sim/simulation.hpp). The scenario (core/scenario.hpp) is the
// constant model; this is the data.
#include <cstdint>
#include <string>
#include <vector>

#include "core/state.hpp"
#include "core/vec.hpp"
#include "engine/physics_world.hpp"

namespace skyherd {

// goal.deliver: which sheep were removed at the goal, when, and where they
// stay (WorldState::delivered holds the flags).
struct DeliveryState {
  int count = 0;
  std::int64_t last_step = -1;          // step of the latest delivery, -1: none
  std::vector<std::int64_t> step_of;    // per sheep: its delivery step, -1: not delivered
  std::vector<Vec3> parked_p_m;         // per sheep: where a delivered one stays
};

// What the tick remembers between records.
struct TickMemory {
  std::string last_mode;          // the navigator's mode at the previous record ("" before the first)
  std::int64_t last_replans = -1;  // its replan count at the previous record (-1 before the first)
  std::int64_t navigator_saturations = 0;
  std::int64_t success_step = -1;  // first step with every sheep in the goal, -1: not yet
  bool external_control = false;   // the last tick took the caller's command
  bool stop_requested = false;     // finish() before the end: the next record is the last
  bool done = false;               // the last record was made
};

struct RunState {
  WorldState world;       // step, p, v, delivered flags
  ContactLog contacts;    // pairs in contact and every contact event so far
  DeliveryState delivery;
  TickMemory tick;
};

}  // namespace skyherd
