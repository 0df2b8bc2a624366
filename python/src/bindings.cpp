// skyherd._core: the C++ simulator as the Python package skyherd sees it
// (python/skyherd/__init__.py is the public face; docs/python.md).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "apps/runner.hpp"
#include "controllers/external/external_navigators.hpp"
#include "core/errors.hpp"
#include "python/src/py_simulation.hpp"
#include "python/src/python_navigator.hpp"
#include "scenarios/scenario_io.hpp"

namespace py = pybind11;

namespace skyherd::python {
namespace {

// The structured parts of an InputError: "FILE:LINE:COL: key.path: what is
// wrong (what is allowed)".
struct InputErrorParts {
  std::string file, key, problem, allowed;
  int line = 0, column = 0;
};

// Read back from the message's one format (core/errors.hpp).
InputErrorParts parts_of(const InputError& e) {
  InputErrorParts p;
  std::string rest = e.what();
  // FILE:LINE:COL: (FILE may hold ':'; LINE and COL are digits)
  const size_t head = rest.find(": ");
  if (head != std::string::npos) {
    const std::string loc = rest.substr(0, head);
    const size_t c2 = loc.rfind(':');
    const size_t c1 = c2 == std::string::npos || c2 == 0 ? std::string::npos : loc.rfind(':', c2 - 1);
    auto digits = [](const std::string& x) {
      return !x.empty() && x.find_first_not_of("0123456789") == std::string::npos;
    };
    if (c1 != std::string::npos && digits(loc.substr(c1 + 1, c2 - c1 - 1)) && digits(loc.substr(c2 + 1))) {
      p.file = loc.substr(0, c1);
      p.line = std::stoi(loc.substr(c1 + 1, c2 - c1 - 1));
      p.column = std::stoi(loc.substr(c2 + 1));
      rest = rest.substr(head + 2);
      const size_t key_end = rest.find(": ");
      if (key_end != std::string::npos && rest.find(' ') >= key_end) {
        p.key = rest.substr(0, key_end);
        rest = rest.substr(key_end + 2);
      }
    }
  }
  // "what is wrong (what is allowed)": the last parenthesis at the end.
  if (!rest.empty() && rest.back() == ')') {
    int depth = 0;
    for (size_t i = rest.size(); i-- > 0;) {
      if (rest[i] == ')') ++depth;
      if (rest[i] == '(' && --depth == 0) {
        if (i > 0 && rest[i - 1] == ' ') {
          p.allowed = rest.substr(i + 1, rest.size() - i - 2);
          rest = rest.substr(0, i - 1);
        }
        break;
      }
    }
  }
  p.problem = rest;
  return p;
}

py::dict summary_dict(const RunSummary& r) {
  py::dict d = py::module_::import("json").attr("loads")(r.summary_json);
  return d;
}

// In-process python navigators: the interpreter is the caller's.
std::unique_ptr<Navigator> in_process_factory(const Scenario& s) { return make_python_navigator_here(s); }

}  // namespace
}  // namespace skyherd::python

PYBIND11_MODULE(_core, m) {
  using namespace skyherd;
  using namespace skyherd::python;
  m.doc() = "skyherd's simulator (C++), wrapped for Python";

  static py::exception<InputError> scenario_error(m, "ScenarioError", PyExc_ValueError);
  static py::exception<ControllerError> controller_error(m, "ControllerError", PyExc_RuntimeError);
  static py::exception<NonFiniteError> non_finite_error(m, "NonFiniteError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      const InputErrorParts parts = parts_of(e);
      py::object exc = py::reinterpret_borrow<py::object>(scenario_error)(py::str(e.what()));
      exc.attr("file") = parts.file;
      exc.attr("line") = parts.line;
      exc.attr("column") = parts.column;
      exc.attr("key") = parts.key;
      exc.attr("message") = parts.problem;
      exc.attr("allowed") = parts.allowed;
      PyErr_SetObject(scenario_error.ptr(), exc.ptr());
    } catch (const ControllerError& e) {
      controller_error(e.what());
    } catch (const NonFiniteError& e) {
      non_finite_error(e.what());
    }
  });

  bind_observation(m);
  set_python_navigator_factory(&in_process_factory);

  py::class_<Scenario>(m, "Scenario", "A loaded, checked scenario (core/scenario.hpp); load with load_scenario")
      .def("to_yaml", [](const Scenario& s) { return to_yaml(s); }, "The resolved scenario, as scenario.yaml")
      .def("value", [](const Scenario& s, const std::string& key) { return scenario_value_text(s, key); },
           py::arg("key"), "One key's value as the scenario file writes it")
      .def_property_readonly("n_sheep", [](const Scenario& s) { return s.sheep.count; })
      .def_property_readonly("dt", [](const Scenario& s) { return s.dt_s; }, "[s]")
      .def_property_readonly("duration", [](const Scenario& s) { return s.duration_s; }, "[s]")
      .def_property_readonly("seed", [](const Scenario& s) { return s.seed; })
      .def_property_readonly("max_steps", [](const Scenario& s) { return s.max_steps(); })
      .def_property_readonly("source", [](const Scenario& s) { return s.source_path; })
      .def_property_readonly("navigator_type", [](const Scenario& s) { return scenario_value_text(s, "navigator.type"); })
      .def_property_readonly("navigator_limits",
                             [](const Scenario& s) {
                               const MotionLimits& l = s.navigator.limits;
                               py::dict d;
                               d["v_max_hor_mps"] = l.v_max_hor_mps;
                               d["v_max_up_mps"] = l.v_max_up_mps;
                               d["v_max_down_mps"] = l.v_max_down_mps;
                               d["a_max_hor_mps2"] = l.a_max_hor_mps2;
                               d["a_max_up_mps2"] = l.a_max_up_mps2;
                               d["a_max_down_mps2"] = l.a_max_down_mps2;
                               return d;
                             })
      .def_property_readonly("info", [](const Scenario& s) { return scenario_info(s); },
                             "The scenario_info a controller's constructor receives")
      .def("__repr__", [](const Scenario& s) {
        return "<skyherd Scenario " + s.source_path + ": " + std::to_string(s.sheep.count) + " sheep, navigator " +
               scenario_value_text(s, "navigator.type") + ">";
      });

  m.def("_load_file", [](const std::string& path, const std::vector<std::string>& overrides) {
    return load_scenario(path, overrides);
  });
  m.def("_parse_text", [](const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
    return parse_scenario(text, name, overrides);
  });

  bind_simulation(m);
  bind_env_core(m);
  bind_frame_renderer(m);

  m.def(
      "_run",
      [](const Scenario& s, const std::string& out, bool trajectory, bool video, bool overwrite) {
        RunOptions opt;
        opt.out_dir = out;
        opt.overwrite = overwrite;
        opt.write_trajectory = trajectory;
        opt.video = video;
        const RunSummary r = run_scenario(s, opt);
        py::dict d = summary_dict(r);
        if (!r.render_error.empty()) d["render_error"] = r.render_error;
        return d;
      },
      py::arg("scenario"), py::arg("out"), py::arg("trajectory") = true, py::arg("video") = false,
      py::arg("overwrite") = false);
}
