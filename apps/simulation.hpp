#pragma once
// One run's step loop, wiring the modules in the one direction they flow:
// scenario -> world -> observations -> controllers -> accelerations (capped)
// -> engine step. Recorders read the results; nothing reaches back.
#include <cstdint>
#include <memory>
#include <vector>

#include "agents/sheep_behaviour.hpp"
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
  // accelerations a(k) of every agent for the current step (zero for
  // delivered sheep).
  const std::vector<Vec3>& compute_accelerations();
  // Applies a(k): one engine step (explicit Euler, contact detection), then
  // delivers the sheep now within the goal radius (goal.deliver).
  // Throws NonFiniteError naming the agent, the step and the quantity.
  void advance();

  const Scenario& scenario() const { return s_; }
  const WorldState& state() const { return state_; }
  const std::vector<Vec3>& accelerations() const { return a_; }
  // Contacts at the current positions, without those of delivered sheep.
  const std::vector<Contact>& contacts() const;
  const Navigator& navigator() const { return *navigator_; }
  const NavigatorObservation& navigator_observation() const { return nav_obs_; }
  const SheepBehaviour& sheep_behaviour() const { return *sheep_; }
  double time_s() const { return static_cast<double>(state_.step) * s_.dt_s; }
  // Sheep within the goal radius (delivered sheep stay where they were
  // delivered, inside it, so they count).
  int sheep_in_goal() const;

  // Delivery (goal.deliver; all zero / -1 without it).
  int delivered_count() const { return delivered_count_; }
  double fraction_delivered() const {
    return state_.n_sheep > 0 ? static_cast<double>(delivered_count_) / state_.n_sheep : 0.0;
  }
  bool all_delivered() const { return delivered_count_ == state_.n_sheep; }
  // Step (and time) at which the last sheep so far was delivered; -1 if none.
  std::int64_t last_delivery_step() const { return last_delivery_step_; }
  double last_delivery_time_s() const {
    return last_delivery_step_ < 0 ? -1.0 : static_cast<double>(last_delivery_step_) * s_.dt_s;
  }
  // Per sheep: the step it was delivered at, -1 if not (yet).
  const std::vector<std::int64_t>& delivery_steps() const { return delivery_step_; }

 private:
  static WorldState initial_state(const Scenario& s);
  void observe_navigator();
  void deliver();
  void check_finite(const std::vector<Vec3>& x, const char* quantity, std::int64_t step) const;

  const Scenario& s_;
  WorldState state_;
  PhysicsWorld world_;
  std::unique_ptr<SheepBehaviour> sheep_;
  std::unique_ptr<Navigator> navigator_;
  NavigatorObservation nav_obs_;
  std::vector<Vec3> a_;
  // Delivery.
  int delivered_count_ = 0;
  std::int64_t last_delivery_step_ = -1;
  std::vector<std::int64_t> delivery_step_;
  std::vector<Vec3> delivered_p_m_;    // where each delivered sheep stays
  std::vector<Contact> live_contacts_;  // contacts() once a sheep is delivered
  // Scratch: the undelivered sheep, packed, for the sheep model.
  std::vector<int> live_ids_;
  std::vector<Vec3> live_p_, live_v_, live_a_;
};

}  // namespace skyherd
