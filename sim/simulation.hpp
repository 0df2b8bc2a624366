#pragma once
// The one steppable simulation: `skyherd run`, `skyherd batch`, the tests and
// the Python package all drive this tick. Data flows one way:
//   scenario -> world -> observations -> controllers -> capped accelerations
//   -> engine -> record -> recorders.
//
// One tick (step) in its fixed order (docs/simulation.md):
//   1. observe     what the navigator sees of state k (within R_d)
//   2. sheep       the sheep model's capped accelerations a_s(k)
//   3. navigator   the scenario's navigator acts, or the caller's command is taken
//   4. caps        the navigator's command goes through its cap stage (cap_command);
//                  a command that had to be saturated is counted
//   5. record      the step record of k goes to every recorder
//   6. engine      explicit Euler to k+1, contact detection at p(k+1)
//   7. delivery    goal.deliver: sheep now within the goal radius are removed
// The last state of a run (every sheep in the goal with goal.stop_when_all_in,
// or the duration) is recorded by a final tick that stops after step 5.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "agents/sheep_behaviour.hpp"
#include "controllers/navigator.hpp"
#include "core/scenario.hpp"
#include "core/state.hpp"
#include "core/step_clock.hpp"
#include "engine/physics_world.hpp"
#include "sim/recorder.hpp"
#include "sim/run_state.hpp"
#include "world/sensing.hpp"
#include "world/wind.hpp"

namespace skyherd {

class Simulation {
 public:
  // Copies the scenario (the model: never modified by a run) and resets to
  // its seed.
  explicit Simulation(const Scenario& s);
  ~Simulation();

  // Starts the run afresh: the initial placement, a new world, new sheep and
  // navigator (their memories empty), from `seed` (default: the scenario's).
  // Recorders stay attached and see a new start.
  void reset(std::optional<std::uint64_t> seed = std::nullopt);
  // Recorders are not owned; add them before the first step of a run.
  void add_recorder(Recorder* r) { recorders_.add(r); }

  // What the navigator observes of the current state (eq. (obs), R_d).
  const NavigatorObservation& observe();
  // One tick with the scenario's navigator, or with the caller's navigator
  // acceleration (it goes through the same cap stage). Returns false once
  // the run's last record was made. Throws NonFiniteError naming the agent,
  // the step and the value; std::logic_error when called after the end.
  bool step();
  bool step(const Vec3& navigator_a_mps2);
  // Ends the run: when it has not reached its end, records the current
  // state as the last (the navigator acting as in the previous step; a
  // caller-driven one commands zero), then gives the outcome to every
  // recorder. Call once per run.
  RunOutcome finish();

  // The current state is the run's last: the next step records it and stops.
  bool at_end() const;
  bool done() const { return run_.tick.done; }
  RunOutcome outcome() const;

  const Scenario& scenario() const { return s_; }
  const RunState& run_state() const { return run_; }
  const WorldState& state() const { return run_.world; }
  std::int64_t step_index() const { return run_.world.step; }
  double time_s() const { return clock_.t_s(run_.world.step); }
  const StepClock& clock() const { return clock_; }
  // a(k) of the last tick (zero before the first).
  const std::vector<Vec3>& accelerations() const { return a_; }
  // Contacts at the current positions, without those of delivered sheep.
  const std::vector<Contact>& contacts() const;
  const Navigator& navigator() const { return *navigator_; }
  const SheepBehaviour& sheep_behaviour() const { return *sheep_; }
  int sheep_in_goal() const;

 private:
  bool tick(const Vec3* external_a_mps2);
  void sheep_accelerations();
  Vec3 navigator_command(const Vec3* external_a_mps2);
  void fill_record(bool external, bool saturated);
  void advance();
  void deliver();
  void check_finite(const std::vector<Vec3>& x, const char* quantity) const;
  // Wind and imperfect sensing (docs/world.md), each skipped when off.
  void sample_wind();
  void record_sensing_history();
  void observe_sensed();
  void sheep_accelerations_sensed();

  Scenario s_;
  StepClock clock_;
  RunState run_;
  std::unique_ptr<PhysicsWorld> world_;
  // Behaviours with memory, part of the run's state (docs/simulation.md):
  // the sheep model's per-sheep state (Strömbom: headings, grazing draws)
  // and the navigator's memory (dwa: its plan, recorded clusters, the last
  // seen centroid; strombom fixed_step: the held velocity).
  std::unique_ptr<SheepBehaviour> sheep_;
  std::unique_ptr<Navigator> navigator_;
  RecorderList recorders_;
  bool started_ = false;  // recorders saw start()
  // Run state of the world's extensions (docs/world.md), null when off: every
  // agent's turbulence filter (wind:), the last d + 1 states the observers
  // measure from (sensing:), and the sheep model over one sheep's
  // observation (sensing.sheep.*: each sheep sees its own noisy view).
  std::unique_ptr<WindField> wind_;
  std::vector<Vec3> wind_mps_;  // the wind at each agent at step k (the record's)
  std::unique_ptr<SensingHistory> sensing_history_;
  std::unique_ptr<SheepBehaviour> sensed_sheep_;

  // Per-tick scratch (no state: rebuilt every tick).
  NavigatorObservation nav_obs_;
  std::int64_t nav_obs_step_ = -1;
  std::vector<Vec3> a_;
  StepRecord record_;
  std::vector<Contact> live_contacts_;  // contacts() once a sheep is delivered
  std::vector<int> live_ids_;
  std::vector<Vec3> live_p_, live_v_, live_a_;
  std::vector<std::uint8_t> agents_delivered_;  // sensing: flags of all N + 1 agents
  std::vector<int> sense_candidates_;
  std::vector<SensedAgent> sensed_;
};

}  // namespace skyherd
