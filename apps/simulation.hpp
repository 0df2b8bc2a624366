#pragma once
// One run's step loop, wiring the modules in the one direction they flow:
// scenario -> world -> observations -> controllers -> accelerations (capped)
// -> engine step. Recorders read the results; nothing reaches back.
#include <memory>
#include <vector>

#include "agents/sheep_model.hpp"
#include "controllers/navigator.hpp"
#include "core/scenario.hpp"
#include "core/state.hpp"
#include "engine/physics_world.hpp"

namespace skyherd {

class Simulation {
 public:
  explicit Simulation(const Scenario& s);

  // Observes, runs the sheep model and the navigator, and returns the
  // accelerations a(k) of every agent for the current step.
  const std::vector<Vec3>& compute_accelerations();
  // Applies a(k): one engine step (explicit Euler, contact detection).
  // Throws NonFiniteError naming the agent, the step and the quantity.
  void advance();

  const Scenario& scenario() const { return s_; }
  const WorldState& state() const { return state_; }
  const std::vector<Vec3>& accelerations() const { return a_; }
  const std::vector<Contact>& contacts() const { return world_.contacts(); }
  const Navigator& navigator() const { return *navigator_; }
  const NavigatorObservation& navigator_observation() const { return nav_obs_; }
  double time_s() const { return static_cast<double>(state_.step) * s_.dt_s; }
  int sheep_in_goal() const;

 private:
  static WorldState initial_state(const Scenario& s);
  void observe_navigator();
  void check_finite(const std::vector<Vec3>& x, const char* quantity, std::int64_t step) const;

  const Scenario& s_;
  WorldState state_;
  PhysicsWorld world_;
  SheepModel sheep_model_;
  std::unique_ptr<Navigator> navigator_;
  NavigatorObservation nav_obs_;
  std::vector<Vec3> a_;
};

}  // namespace skyherd
