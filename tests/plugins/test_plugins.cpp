// Navigator plugins for tests/test_plugin_navigator.cpp, one shared library
// per behaviour (the compile definition PLUGIN_KIND picks it):
//   constant   a = params.a (a list of 3 numbers), mode "steady"; act() fails
//              at params.fail_at_step, returns NaN at params.nan_at_step
//   version    the same, claiming API version 999
//   no_entry   exports no entry point
//   refuse     create() fails
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "skyherd/navigator_plugin.h"
#include "skyherd/navigator_plugin.hpp"

namespace {

struct Constant {
  Constant(const skyherd_scenario_info& info, const skyherd::plugin::Params& p)
      : a(p.numbers("a")), fail_at(p.integer("fail_at_step", -1)), nan_at(p.integer("nan_at_step", -1)) {
    if (a.size() != 3) a = {0, 0, 0};
    if (info.n_sheep <= 0) throw std::runtime_error("no sheep");
  }
  std::array<double, 3> act(const skyherd_observation& obs) {
    if (obs.step == fail_at) throw std::runtime_error("deliberate failure at step " + std::to_string(obs.step));
    if (obs.step == nan_at) return {NAN, 0, 0};
    return {a[0], a[1], a[2]};
  }
  const char* status() const { return "steady"; }
  std::vector<double> a;
  long long fail_at, nan_at;
};

struct Refuse {
  Refuse(const skyherd_scenario_info&, const skyherd::plugin::Params&) {
    throw std::runtime_error("this plugin refuses every scenario");
  }
  std::array<double, 3> act(const skyherd_observation&) { return {0, 0, 0}; }
};

}  // namespace

#if PLUGIN_KIND == 1
SKYHERD_NAVIGATOR_PLUGIN(Constant, "constant")
#elif PLUGIN_KIND == 2
extern "C" SKYHERD_PLUGIN_EXPORT const skyherd_navigator_plugin* skyherd_navigator_plugin_entry(void) {
  static skyherd_navigator_plugin t = *skyherd::plugin::detail::table<Constant>("future");
  t.api_version = 999;
  return &t;
}
#elif PLUGIN_KIND == 3
extern "C" SKYHERD_PLUGIN_EXPORT int skyherd_something_else(void) { return 0; }
#elif PLUGIN_KIND == 4
SKYHERD_NAVIGATOR_PLUGIN(Refuse, "refuse")
#endif
