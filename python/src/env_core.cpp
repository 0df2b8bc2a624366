// The per-step work of skyherd.env.HerdingEnv in C++ (docs/python.md, "The
// environment"): the action scaled to the caps, one tick, the fixed-size
// observation, and the quantities the reward is made of. Python then only
// combines a few floats, which is what makes 50,000 steps/s reachable.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>  // std::optional seeds

#include "python/src/py_simulation.hpp"

namespace skyherd::python {
namespace {

// Per-sheep slot of the observation: mask, p - goal (3), v (3).
constexpr int kSheepSlot = 7;
// The navigator's part: p - goal (3), v (3).
constexpr int kNavigatorPart = 6;

class EnvCore {
 public:
  explicit EnvCore(PySimulation* sim) : sim_(sim) {
    const Scenario& s = sim->sim().scenario();
    n_ = s.sheep.count;
    lim_ = s.navigator.limits;
  }

  int obs_size() const { return kNavigatorPart + kSheepSlot * n_; }

  py::tuple reset(std::optional<std::uint64_t> seed) {
    sim_->reset(seed);
    contacts_.clear();
    remember_contacts();
    return py::make_tuple(observation(), flock_distance());
  }

  // (obs, terminated, truncated, flock distance [m], contacts begun, sheep in goal)
  py::tuple step(py::handle action) {
    const Vec3 u = vec3_from(action, "action");
    // Normalised to the caps: x, y by a_max_hor, z by a_max_up or a_max_down.
    const Vec3 a(u.x() * lim_.a_max_hor_mps2, u.y() * lim_.a_max_hor_mps2,
                 u.z() * (u.z() >= 0 ? lim_.a_max_up_mps2 : lim_.a_max_down_mps2));
    sim_->step(&a);
    const int begun = remember_contacts();
    const Simulation& sim = sim_->sim();
    const int in_goal = sim.sheep_in_goal();
    const bool terminated = in_goal == n_;
    const bool truncated = !terminated && sim.step_index() >= sim.scenario().max_steps();
    return py::make_tuple(observation(), terminated, truncated, flock_distance(), begun, in_goal);
  }

  py::array_t<double> observation() {
    py::array_t<double> out(obs_size());
    double* o = out.mutable_data();
    std::fill(o, o + obs_size(), 0.0);
    const Simulation& sim = sim_->sim();
    const WorldState& st = sim.state();
    const Vec3& goal = sim.scenario().goal_m;
    const int nav = st.navigator_index();
    for (int c = 0; c < 3; ++c) o[c] = st.p_m[nav][c] - goal[c], o[3 + c] = st.v_mps[nav][c];
    for (const int i : sim_->sim().observe().sheep_ids) {
      double* slot = o + kNavigatorPart + kSheepSlot * i;
      slot[0] = 1.0;
      for (int c = 0; c < 3; ++c) slot[1 + c] = st.p_m[i][c] - goal[c], slot[4 + c] = st.v_mps[i][c];
    }
    return out;
  }

  // Mean distance of the sheep to the goal's centre [m].
  double flock_distance() const {
    const Simulation& sim = sim_->sim();
    const WorldState& st = sim.state();
    double sum = 0;
    for (int i = 0; i < n_; ++i) sum += (st.p_m[i] - sim.scenario().goal_m).norm();
    return n_ > 0 ? sum / n_ : 0.0;
  }

 private:
  // Pairs (ground included) touching now that did not in the previous
  // state; remembers the current ones.
  int remember_contacts() {
    const std::vector<Contact>& now = sim_->sim().contacts();
    int begun = 0;
    size_t j = 0;
    for (const Contact& c : now) {  // both lists sorted by (a, b)
      while (j < contacts_.size() && contacts_[j] < std::make_pair(c.a, c.b)) ++j;
      if (j == contacts_.size() || contacts_[j] != std::make_pair(c.a, c.b)) ++begun;
    }
    contacts_.clear();
    for (const Contact& c : now) contacts_.emplace_back(c.a, c.b);
    return begun;
  }

  PySimulation* sim_;
  int n_ = 0;
  MotionLimits lim_;
  std::vector<std::pair<int, int>> contacts_;
};

}  // namespace

void bind_env_core(py::module_& m) {
  py::class_<EnvCore>(m, "_EnvCore", "The per-step work of skyherd.env.HerdingEnv")
      .def(py::init<PySimulation*>(), py::arg("sim"), py::keep_alive<1, 2>())
      .def_property_readonly("obs_size", &EnvCore::obs_size)
      .def("reset", &EnvCore::reset, py::arg("seed") = py::none())
      .def("step", &EnvCore::step, py::arg("action"))
      .def("observation", &EnvCore::observation)
      .def("flock_distance", &EnvCore::flock_distance);
}

}  // namespace skyherd::python
