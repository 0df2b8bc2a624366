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
  return st;
}

Simulation::Simulation(const Scenario& s)
    : s_(s),
      state_(initial_state(s)),
      world_(EngineConfig{s.dt_s, s.r_indiv_m, s.sheep.count, s.contact_response}, state_),
      sheep_model_(s.sheep.model, s.sheep.limits, s.r_safe_m, s.sheep.sensing_radius_m),
      navigator_(make_navigator(s)),
      a_(state_.p_m.size(), Vec3::Zero()) {}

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
  nav_obs_.sheep_p_m.clear();
  nav_obs_.sheep_v_mps.clear();
  for (int i : nav_obs_.sheep_ids) {
    nav_obs_.sheep_p_m.push_back(state_.p_m[i]);
    nav_obs_.sheep_v_mps.push_back(state_.v_mps[i]);
  }
}

const std::vector<Vec3>& Simulation::compute_accelerations() {
  const int nav = state_.navigator_index();
  const SheepPopulation pop{state_.p_m.data(), state_.v_mps.data(), state_.n_sheep,
                            &state_.p_m[nav]};
  sheep_model_.accelerations(pop, a_.data());
  observe_navigator();
  a_[nav] = navigator_->act(nav_obs_);
  check_finite(a_, "acceleration", state_.step);
  return a_;
}

void Simulation::advance() {
  world_.step(a_, &state_);
  check_finite(state_.p_m, "position", state_.step);
  check_finite(state_.v_mps, "velocity", state_.step);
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
