// The shipped sheep constants do what docs/parameters.md says they do.
#include <gtest/gtest.h>

#include <cmath>

#include "agents/sheep_model.hpp"
#include "core/integrator.hpp"
#include "scenarios/scenario_io.hpp"

namespace skyherd {
namespace {

const std::string kPaper = std::string(SKYHERD_SOURCE_DIR) + "/scenarios/paper_dispersed.yaml";

// Root of w_coh d = w_sep / dbar(d)^2 by bisection (the two-sheep balance).
double balance_spacing(const SheepModelParams& m, double r_safe) {
  auto f = [&](double d) {
    const double db = smoothed_inflated_distance(d, r_safe, m.delta_m);
    return m.w_coh * d - m.w_sep / (db * db);
  };
  double lo = 2 * r_safe, hi = 100;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0 ? lo : hi) = mid;
  }
  return lo;
}

TEST(ModelConstants, TwoSheepSettleAtTheBalanceWellInsideSensingRange) {
  const Scenario s = load_scenario(kPaper);
  const SheepModelParams& m = s.sheep.model;
  const double d_star = balance_spacing(m, s.r_safe_m);
  EXPECT_GT(d_star, 2 * s.r_safe_m + 1.0);
  EXPECT_LT(d_star, 0.5 * s.sheep.sensing_radius_m);
  // Simulated with the model itself, two sheep 6 m apart come to rest at d*.
  SheepModel model(m, s.sheep.limits, s.r_safe_m, s.sheep.sensing_radius_m);
  std::vector<Vec3> p = {{0, 0, 20}, {6, 0, 20}}, v(2, Vec3::Zero()), a(2);
  for (int k = 0; k < 5000; ++k) {
    model.accelerations({p.data(), v.data(), 2, nullptr}, a.data());
    for (int i = 0; i < 2; ++i) euler_step(&p[i], &v[i], a[i], s.dt_s);
  }
  EXPECT_NEAR((p[1] - p[0]).norm(), d_star, 1e-6);
  EXPECT_LT(v[0].norm() + v[1].norm(), 1e-9);
}

TEST(ModelConstants, NavigatorAtStandoffMovesTheNearestSheepAtAFractionOfItsCap) {
  const Scenario s = load_scenario(kPaper);
  const SheepModelParams& m = s.sheep.model;
  const double d = s.navigator.dwa.critics.position.standoff_m;
  const double db = smoothed_inflated_distance(d, s.r_safe_m, m.delta_m);
  const double v_ref = m.w_esc / (db * db);
  const double cap = s.sheep.limits.v_max_hor_mps;
  EXPECT_GT(v_ref, 0.2 * cap);  // a real push...
  EXPECT_LT(v_ref, 0.6 * cap);  // ...that alignment, not the cap, spreads to the cluster
  EXPECT_LT(d, s.sheep.sensing_radius_m);  // the sheep sees the navigator at its standoff
}

}  // namespace
}  // namespace skyherd
