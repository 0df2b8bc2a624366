#pragma once
// skyherd.Simulation: the C++ Simulation (sim/simulation.hpp) as Python sees
// it, with the state as read-only numpy views that stay valid across steps
// and resets (they are the wrapper's own arrays, refreshed after every step
// once asked for). The one place the package assumes one navigator: agent
// N is it (as in trajectory.csv).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <vector>

#include "sim/simulation.hpp"

namespace skyherd::python {

namespace py = pybind11;

class PySimulation {
 public:
  explicit PySimulation(const Scenario& s);

  void reset(std::optional<std::uint64_t> seed);
  bool step(const Vec3* navigator_a_mps2);  // nullptr: the scenario's navigator
  RunOutcome finish();
  void add_recorder(py::object recorder, Recorder* r);

  Simulation& sim() { return *sim_; }
  const Simulation& sim() const { return *sim_; }
  // (N + 1) x 3, sheep first, read-only.
  py::array positions();
  py::array velocities();
  // Contact events of the run so far (for the environment's reward).
  std::size_t contact_events() const { return sim_->run_state().contacts.events().size(); }

 private:
  void sync();

  std::unique_ptr<Simulation> sim_;
  std::vector<py::object> recorders_;  // kept alive while attached
  bool stepped_ = false;               // a step was made since the last reset
  bool views_ = false;                 // positions or velocities were asked for
  py::array_t<double> p_, v_;
};

// "a" as 3 finite-or-not doubles: a numpy array or sequence of shape (3,).
// Throws py::value_error naming what it got.
Vec3 vec3_from(py::handle a, const char* what);

void bind_simulation(py::module_& m);
void bind_env_core(py::module_& m);
void bind_frame_renderer(py::module_& m);

}  // namespace skyherd::python
