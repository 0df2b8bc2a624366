#include "sim/simulation.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "agents/caps.hpp"
#include "agents/observation.hpp"
#include "core/errors.hpp"
#include "scenarios/placement.hpp"
#include "world/scenario_obstacles.hpp"

namespace skyherd {

namespace {

// sensing.sheep.*: the radius the sheep model is built with when the sensing
// has already chosen what each sheep sees: every agent it is given counts.
constexpr double kSensedSheepRadius_m = 1e9;

WorldState initial_world(const Scenario& s) {
  WorldState st;
  st.n_sheep = s.sheep.count;
  st.p_m = initial_sheep_positions(s);
  st.p_m.push_back(s.navigator.start_m);
  st.v_mps.assign(st.p_m.size(), Vec3::Zero());
  st.delivered.assign(s.sheep.count, 0);
  return st;
}

}  // namespace

Simulation::Simulation(const Scenario& s) : s_(s), clock_(s.dt_s) { reset(); }

Simulation::~Simulation() = default;

void Simulation::reset(std::optional<std::uint64_t> seed) {
  if (seed) s_.seed = *seed;
  run_ = RunState{};
  run_.world = initial_world(s_);
  run_.delivery.step_of.assign(s_.sheep.count, -1);
  run_.delivery.parked_p_m.assign(s_.sheep.count, Vec3::Zero());
  world_.reset();  // one Bullet world at a time
  // The obstacles for exact distances only (Bullet finds the pairs): no index.
  const EngineConfig engine{s_.dt_s, s_.r_indiv_m, s_.sheep.count, s_.contact_response,
                            scenario_obstacle_set(s_, 0)};
  world_ = std::make_unique<PhysicsWorld>(engine, run_.world);
  sheep_ = make_world_sheep_behaviour(s_);
  navigator_ = make_navigator(s_);
  a_.assign(run_.world.p_m.size(), Vec3::Zero());
  nav_obs_step_ = -1;
  started_ = false;
  deliver();  // sheep that start within the goal radius
  const int n_agents = static_cast<int>(run_.world.p_m.size());
  wind_.reset();
  if (s_.wind.active()) {
    wind_ = std::make_unique<WindField>(s_.wind, s_.dt_s, s_.seed, n_agents);
    wind_mps_.assign(n_agents, Vec3::Zero());
  }
  sensing_history_.reset();
  sensed_sheep_.reset();
  if (s_.sensing.navigator.active() || s_.sensing.sheep.active()) {
    const int d = std::max(s_.sensing.navigator.delay_steps, s_.sensing.sheep.delay_steps);
    sensing_history_ = std::make_unique<SensingHistory>(n_agents, d);
    record_sensing_history();
  }
  if (s_.sensing.sheep.active()) {
    // The sheep's own range test is the sensing's, on the true positions
    // (world/sensing.hpp): the model then takes every agent it is given.
    Scenario wide = s_;
    wide.sheep.sensing_radius_m = kSensedSheepRadius_m;
    wide.sheep.strombom.r_s_m = kSensedSheepRadius_m;
    sensed_sheep_ = make_world_sheep_behaviour(wide);
  }
}

// The state of step k as the observers measure it (after delivery: a sheep
// delivered at k is not seen from k on, with delay from k + d on).
void Simulation::record_sensing_history() {
  if (!sensing_history_) return;
  const WorldState& st = run_.world;
  agents_delivered_.assign(st.p_m.size(), 0);
  for (int i = 0; i < st.n_sheep; ++i) agents_delivered_[i] = st.delivered[i];
  sensing_history_->record(st.step, st.p_m, st.v_mps, agents_delivered_);
}

// The wind at every agent at p(k), before anything acts on step k.
void Simulation::sample_wind() {
  if (!wind_) return;
  const WorldState& st = run_.world;
  const double t = time_s();
  for (int i = 0; i < static_cast<int>(st.p_m.size()); ++i) wind_mps_[i] = wind_->sample(i, t, st.p_m[i]);
}

const NavigatorObservation& Simulation::observe() {
  const WorldState& st = run_.world;
  if (nav_obs_step_ == st.step) return nav_obs_;
  nav_obs_step_ = st.step;
  const int nav = st.navigator_index();
  nav_obs_.step = st.step;
  nav_obs_.t_s = time_s();
  nav_obs_.p_m = st.p_m[nav];
  nav_obs_.v_mps = st.v_mps[nav];
  nav_obs_.goal_m = s_.goal_m;
  nav_obs_.goal_radius_m = s_.goal_radius_m;
  if (s_.sensing.navigator.active()) {
    observe_sensed();
    return nav_obs_;
  }
  nav_obs_.sheep_ids = sheep_within(st.p_m.data(), st.n_sheep, nav_obs_.p_m, s_.navigator.sensing_radius_m);
  if (run_.delivery.count > 0) {  // delivered sheep are no longer observed
    std::vector<int> seen;
    for (int i : nav_obs_.sheep_ids)
      if (!st.is_delivered(i)) seen.push_back(i);
    nav_obs_.sheep_ids.swap(seen);
  }
  nav_obs_.sheep_p_m.clear();
  nav_obs_.sheep_v_mps.clear();
  for (int i : nav_obs_.sheep_ids) {
    nav_obs_.sheep_p_m.push_back(st.p_m[i]);
    nav_obs_.sheep_v_mps.push_back(st.v_mps[i]);
  }
  return nav_obs_;
}

// sensing.navigator.*: the sheep the navigator measured at m = k - d
// (within R_d on the true positions, not dropped), with noise; its own state
// exact (world/sensing.hpp).
void Simulation::observe_sensed() {
  const WorldState& st = run_.world;
  sense_candidates_.resize(st.n_sheep);
  for (int i = 0; i < st.n_sheep; ++i) sense_candidates_[i] = i;
  sense_agents(s_.sensing.navigator, s_.seed, ObserverKind::Navigator, *sensing_history_,
               st.navigator_index(), st.step, s_.navigator.sensing_radius_m, sense_candidates_, &sensed_);
  nav_obs_.sheep_ids.clear();
  nav_obs_.sheep_p_m.clear();
  nav_obs_.sheep_v_mps.clear();
  for (const SensedAgent& a : sensed_) {
    nav_obs_.sheep_ids.push_back(a.agent);
    nav_obs_.sheep_p_m.push_back(a.p_m);
    nav_obs_.sheep_v_mps.push_back(a.v_mps);
  }
}

// sensing.sheep.*: each undelivered sheep's acceleration from its own
// observation (the sheep it measured at m = k - d within R_s, the navigator
// within the model's navigator range, both on the true positions, with
// noise; its own state exact): one population per sheep, the sheep first
// and the only active one.
void Simulation::sheep_accelerations_sensed() {
  WorldState& st = run_.world;
  const int nav = st.navigator_index();
  // Strömbom's sheep notice the navigator within r_s, the paper's within R_s.
  const double nav_range_m = s_.sheep.model_type == SheepModelType::Strombom
                                 ? s_.sheep.strombom.r_s_m
                                 : s_.sheep.sensing_radius_m;
  sense_candidates_.resize(st.n_sheep);
  for (int i = 0; i < st.n_sheep; ++i) sense_candidates_[i] = i;
  const std::vector<int> navigator_only(1, nav);
  for (int i = 0; i < st.n_sheep; ++i) {
    a_[i] = Vec3::Zero();
    if (st.is_delivered(i)) continue;
    sense_agents(s_.sensing.sheep, s_.seed, ObserverKind::Sheep, *sensing_history_, i, st.step,
                 s_.sheep.sensing_radius_m, sense_candidates_, &sensed_);
    live_ids_.assign(1, i);
    live_p_.assign(1, st.p_m[i]);
    live_v_.assign(1, st.v_mps[i]);
    for (const SensedAgent& a : sensed_) {
      live_ids_.push_back(a.agent);
      live_p_.push_back(a.p_m);
      live_v_.push_back(a.v_mps);
    }
    // The navigator's draws are keyed by (observer, navigator, m) like any
    // other agent's: a call of its own changes none of them.
    sense_agents(s_.sensing.sheep, s_.seed, ObserverKind::Sheep, *sensing_history_, i, st.step,
                 nav_range_m, navigator_only, &sensed_);
    const bool sees_nav = !sensed_.empty();
    const Vec3 nav_p = sees_nav ? sensed_[0].p_m : Vec3::Zero();
    const SheepPopulation pop{live_p_.data(), live_v_.data(), static_cast<int>(live_p_.size()),
                              sees_nav ? &nav_p : nullptr, 1, live_ids_.data(), st.step};
    sensed_sheep_->accelerations(pop, &a_[i]);
  }
}

// The sheep model over the undelivered sheep (all of them, or packed with
// their ids: a model with per-sheep state keys it by id).
void Simulation::sheep_accelerations() {
  WorldState& st = run_.world;
  const int nav = st.navigator_index();
  if (sensed_sheep_) return sheep_accelerations_sensed();
  if (run_.delivery.count == 0) {
    const SheepPopulation pop{st.p_m.data(), st.v_mps.data(), st.n_sheep, &st.p_m[nav], -1, nullptr, st.step};
    sheep_->accelerations(pop, a_.data());
    return;
  }
  live_ids_.clear();
  live_p_.clear();
  live_v_.clear();
  for (int i = 0; i < st.n_sheep; ++i) {
    a_[i] = Vec3::Zero();
    if (st.is_delivered(i)) continue;
    live_ids_.push_back(i);
    live_p_.push_back(st.p_m[i]);
    live_v_.push_back(st.v_mps[i]);
  }
  const int m = static_cast<int>(live_ids_.size());
  live_a_.assign(m, Vec3::Zero());
  if (m > 0) {
    const SheepPopulation pop{live_p_.data(), live_v_.data(), m, &st.p_m[nav], -1, live_ids_.data(), st.step};
    sheep_->accelerations(pop, live_a_.data());
  }
  for (int k = 0; k < m; ++k) a_[live_ids_[k]] = live_a_[k];
}

Vec3 Simulation::navigator_command(const Vec3* external) {
  const NavigatorObservation& obs = observe();
  const Vec3 cmd = external ? *external : navigator_->act(obs);
  if (!cmd.allFinite()) {
    std::ostringstream msg;
    msg << "non-finite acceleration command of navigator agent " << run_.world.navigator_index()
        << " at step " << run_.world.step << " (t = " << clock_.format_t(run_.world.step)
        << " s): " << cmd.transpose() << (external ? " (given by the caller)" : "");
    throw NonFiniteError(msg.str());
  }
  return cmd;
}

bool Simulation::step() { return tick(nullptr); }
bool Simulation::step(const Vec3& navigator_a_mps2) { return tick(&navigator_a_mps2); }

bool Simulation::tick(const Vec3* external) {
  if (run_.tick.done) throw std::logic_error("Simulation::step: the run has ended (reset() starts another)");
  if (!started_) {
    recorders_.start(s_, run_.world);
    started_ = true;
  }
  WorldState& st = run_.world;
  const int nav = st.navigator_index();
  sample_wind();                                              // the wind at p(k)
  observe();                                                  // 1.
  sheep_accelerations();                                      // 2.
  const Vec3 cmd = navigator_command(external);               // 3.
  const CappedCommand capped = cap_command(s_.navigator.limits, st.v_mps[nav], cmd, s_.dt_s);  // 4.
  a_[nav] = capped.a_mps2;
  if (capped.saturated) ++run_.tick.navigator_saturations;
  run_.tick.external_control = external != nullptr;
  check_finite(a_, "acceleration");
  fill_record(external != nullptr, capped.saturated);         // 5.
  recorders_.record(record_);
  if (record_.last) {
    run_.tick.done = true;
    return false;
  }
  advance();                                                  // 6., 7.
  return true;
}

void Simulation::fill_record(bool external, bool saturated) {
  const WorldState& st = run_.world;
  TickMemory& mem = run_.tick;
  StepRecord& r = record_;
  const std::size_t events_before = run_.contacts.events().size();
  run_.contacts.observe(st.step, contacts());
  r.step = st.step;
  r.t_s = time_s();
  r.state = &st;
  r.a_mps2 = &a_;
  r.contacts = &contacts();
  r.contact_log = &run_.contacts;
  r.contacts_begun = static_cast<int>(run_.contacts.events().size() - events_before);
  const NavigatorStatus& status = navigator_->status();
  r.navigator = &status;
  r.wind_mps = wind_ ? &wind_mps_ : nullptr;
  r.replanned = status.replans != mem.last_replans;
  mem.last_replans = status.replans;
  r.mode_changed = status.mode != mem.last_mode;
  r.previous_mode = mem.last_mode;
  mem.last_mode = status.mode;
  r.external_control = external;
  r.navigator_saturated = saturated;
  r.sheep_in_goal = sheep_in_goal();
  r.goal_reached = mem.success_step < 0 && r.sheep_in_goal == st.n_sheep;
  if (r.goal_reached) mem.success_step = st.step;
  r.last = st.step >= s_.max_steps() || (mem.success_step >= 0 && s_.stop_when_all_in_goal) ||
           mem.stop_requested;
  r.sample = st.step % s_.record_every == 0 || r.last;
}

bool Simulation::at_end() const {
  if (run_.tick.done) return true;
  const bool success = run_.tick.success_step >= 0 || sheep_in_goal() == run_.world.n_sheep;
  return run_.world.step >= s_.max_steps() || (success && s_.stop_when_all_in_goal);
}

void Simulation::advance() {
  WorldState& st = run_.world;
  // Each agent's turbulence moves on from its p(k), v(k) (the wind of step
  // k was sampled before anything acted).
  if (wind_)
    for (int i = 0; i < st.n_agents(); ++i) wind_->advance(i, st.step, st.p_m[i], st.v_mps[i]);
  // The engine checks the new state is finite and names the agent and step.
  world_->step(a_, &st, wind_ ? &wind_mps_ : nullptr);
  // Delivered sheep stay put even if a bounce pushed their body.
  for (int i = 0; i < st.n_sheep && run_.delivery.count > 0; ++i)
    if (st.is_delivered(i)) {
      st.p_m[i] = run_.delivery.parked_p_m[i];
      st.v_mps[i] = Vec3::Zero();
    }
  deliver();
  record_sensing_history();
}

// goal.deliver: every undelivered sheep now within the goal radius is
// removed: flagged, stopped where it is (v = 0: a removal, not a manoeuvre)
// and from now on left out of observations, the sheep model and contacts.
void Simulation::deliver() {
  WorldState& st = run_.world;
  DeliveryState& d = run_.delivery;
  if (s_.deliver) {
    for (int i = 0; i < st.n_sheep; ++i) {
      if (st.is_delivered(i) || (st.p_m[i] - s_.goal_m).norm() > s_.goal_radius_m) continue;
      st.delivered[i] = 1;
      st.v_mps[i] = Vec3::Zero();
      d.parked_p_m[i] = st.p_m[i];
      d.step_of[i] = st.step;
      d.last_step = st.step;
      ++d.count;
    }
  }
  if (d.count == 0) return;
  live_contacts_.clear();
  for (const Contact& c : world_->contacts())
    if (!st.is_delivered(c.a) && !st.is_delivered(c.b)) live_contacts_.push_back(c);
}

const std::vector<Contact>& Simulation::contacts() const {
  return run_.delivery.count > 0 ? live_contacts_ : world_->contacts();
}

RunOutcome Simulation::finish() {
  if (!run_.tick.done && started_) {
    // Stopped before its end: the current state is the last record.
    const Vec3 zero = Vec3::Zero();
    run_.tick.stop_requested = true;
    tick(run_.tick.external_control ? &zero : nullptr);
  }
  run_.contacts.close(run_.world.step + 1);
  const RunOutcome out = outcome();
  recorders_.finish(out);
  return out;
}

RunOutcome Simulation::outcome() const {
  RunOutcome o;
  const TickMemory& mem = run_.tick;
  o.success = mem.success_step >= 0;
  o.completion_time_s = o.success ? clock_.t_s(mem.success_step) : -1.0;
  o.steps = run_.world.step;
  o.final_time_s = time_s();
  o.sheep_in_goal = sheep_in_goal();
  o.delivered = run_.delivery.count;
  o.fraction_delivered = s_.sheep.count > 0 ? static_cast<double>(o.delivered) / s_.sheep.count : 0.0;
  o.last_delivery_time_s = run_.delivery.last_step < 0 ? -1.0 : clock_.t_s(run_.delivery.last_step);
  o.navigator_saturations = mem.navigator_saturations;
  o.navigator = &navigator_->status();
  o.contacts = &run_.contacts;
  return o;
}

void Simulation::check_finite(const std::vector<Vec3>& x, const char* quantity) const {
  for (int i = 0; i < static_cast<int>(x.size()); ++i) {
    if (x[i].allFinite()) continue;
    std::ostringstream msg;
    msg << "non-finite " << quantity << " of " << role_name(run_.world.role(i)) << " agent " << i
        << " at step " << run_.world.step << " (t = " << clock_.format_t(run_.world.step)
        << " s): " << x[i].transpose();
    throw NonFiniteError(msg.str());
  }
}

int Simulation::sheep_in_goal() const {
  const WorldState& st = run_.world;
  int n = 0;
  for (int i = 0; i < st.n_sheep; ++i)
    if ((st.p_m[i] - s_.goal_m).norm() <= s_.goal_radius_m) ++n;
  return n;
}

}  // namespace skyherd
