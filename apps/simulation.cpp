#include "apps/simulation.hpp"

#include <cmath>
#include <sstream>

#include "agents/observation.hpp"
#include "core/errors.hpp"
#include "scenarios/placement.hpp"

namespace skyherd {

WorldState Simulation::initial_state(const Scenario& s) {
  WorldState st;
  st.n_sheep = s.sheep.count;
  st.p_m = initial_sheep_positions(s);
  st.p_m.push_back(s.navigator.start_m);
  st.v_mps.assign(st.p_m.size(), Vec3::Zero());
  st.delivered.assign(s.sheep.count, 0);
  return st;
}

Simulation::Simulation(const Scenario& s)
    : s_(s),
      state_(initial_state(s)),
      world_(EngineConfig{s.dt_s, s.r_indiv_m, s.sheep.count, s.contact_response}, state_),
      sheep_(make_world_sheep_behaviour(s)),
      navigator_(make_navigator(s)),
      a_(state_.p_m.size(), Vec3::Zero()),
      delivery_step_(s.sheep.count, -1),
      delivered_p_m_(s.sheep.count, Vec3::Zero()) {
  deliver();  // sheep that start within the goal radius
}

void Simulation::observe_navigator() {
  const int nav = state_.navigator_index();
  nav_obs_.step = state_.step;
  nav_obs_.t_s = time_s();
  nav_obs_.p_m = state_.p_m[nav];
  nav_obs_.v_mps = state_.v_mps[nav];
  nav_obs_.goal_m = s_.goal_m;
  nav_obs_.goal_radius_m = s_.goal_radius_m;
  nav_obs_.sheep_ids =
      sheep_within(state_.p_m.data(), state_.n_sheep, nav_obs_.p_m, s_.navigator.sensing_radius_m);
  if (delivered_count_ > 0) {  // delivered sheep are no longer observed
    std::vector<int> seen;
    for (int i : nav_obs_.sheep_ids)
      if (!state_.is_delivered(i)) seen.push_back(i);
    nav_obs_.sheep_ids.swap(seen);
  }
  nav_obs_.sheep_p_m.clear();
  nav_obs_.sheep_v_mps.clear();
  for (int i : nav_obs_.sheep_ids) {
    nav_obs_.sheep_p_m.push_back(state_.p_m[i]);
    nav_obs_.sheep_v_mps.push_back(state_.v_mps[i]);
  }
}

const std::vector<Vec3>& Simulation::compute_accelerations() {
  const int nav = state_.navigator_index();
  if (delivered_count_ == 0) {
    const SheepPopulation pop{state_.p_m.data(), state_.v_mps.data(), state_.n_sheep,
                              &state_.p_m[nav], -1, nullptr, state_.step};
    sheep_->accelerations(pop, a_.data());
  } else {
    // The undelivered sheep only, packed, with their ids (a model with
    // per-sheep state keys it by id).
    live_ids_.clear();
    live_p_.clear();
    live_v_.clear();
    for (int i = 0; i < state_.n_sheep; ++i) {
      a_[i] = Vec3::Zero();
      if (state_.is_delivered(i)) continue;
      live_ids_.push_back(i);
      live_p_.push_back(state_.p_m[i]);
      live_v_.push_back(state_.v_mps[i]);
    }
    const int m = static_cast<int>(live_ids_.size());
    live_a_.assign(m, Vec3::Zero());
    if (m > 0) {
      const SheepPopulation pop{live_p_.data(), live_v_.data(), m, &state_.p_m[nav], -1,
                                live_ids_.data(), state_.step};
      sheep_->accelerations(pop, live_a_.data());
    }
    for (int k = 0; k < m; ++k) a_[live_ids_[k]] = live_a_[k];
  }
  observe_navigator();
  a_[nav] = navigator_->act(nav_obs_);
  check_finite(a_, "acceleration", state_.step);
  return a_;
}

void Simulation::advance() {
  world_.step(a_, &state_);
  // Delivered sheep stay put even if a bounce pushed their body.
  for (int i = 0; i < state_.n_sheep && delivered_count_ > 0; ++i)
    if (state_.is_delivered(i)) {
      state_.p_m[i] = delivered_p_m_[i];
      state_.v_mps[i] = Vec3::Zero();
    }
  check_finite(state_.p_m, "position", state_.step);
  check_finite(state_.v_mps, "velocity", state_.step);
  deliver();
}

// goal.deliver: every undelivered sheep now within the goal radius is
// removed: flagged, stopped where it is (v = 0: a removal, not a manoeuvre)
// and from now on left out of observations, the sheep model and contacts.
void Simulation::deliver() {
  if (s_.deliver) {
    for (int i = 0; i < state_.n_sheep; ++i) {
      if (state_.is_delivered(i) || (state_.p_m[i] - s_.goal_m).norm() > s_.goal_radius_m)
        continue;
      state_.delivered[i] = 1;
      state_.v_mps[i] = Vec3::Zero();
      delivered_p_m_[i] = state_.p_m[i];
      delivery_step_[i] = state_.step;
      last_delivery_step_ = state_.step;
      ++delivered_count_;
    }
  }
  if (delivered_count_ == 0) return;
  live_contacts_.clear();
  for (const Contact& c : world_.contacts())
    if (!state_.is_delivered(c.a) && !state_.is_delivered(c.b)) live_contacts_.push_back(c);
}

const std::vector<Contact>& Simulation::contacts() const {
  return delivered_count_ > 0 ? live_contacts_ : world_.contacts();
}

void Simulation::check_finite(const std::vector<Vec3>& x, const char* quantity,
                              std::int64_t step) const {
  for (int i = 0; i < static_cast<int>(x.size()); ++i) {
    if (x[i].allFinite()) continue;
    std::ostringstream msg;
    msg << "non-finite " << quantity << " of " << role_name(state_.role(i)) << " agent " << i
        << " at step " << step << " (t = " << static_cast<double>(step) * s_.dt_s
        << " s): " << x[i].transpose();
    throw NonFiniteError(msg.str());
  }
}

int Simulation::sheep_in_goal() const {
  int n = 0;
  for (int i = 0; i < state_.n_sheep; ++i)
    if ((state_.p_m[i] - s_.goal_m).norm() <= s_.goal_radius_m) ++n;
  return n;
}

}  // namespace skyherd
