// The `centroid` baseline (docs/baselines.md) as a navigator plugin: plain
// C++ on the C API of <skyherd/navigator_plugin.h>, no skyherd library.
// It does the floating-point operations of controllers/centroid_navigator.cpp
// in the same order, so its run equals the built-in one bit for bit
// (scripts/test_install.sh compares the trajectories).
//
// Every step: brake while a sheep is closer than hold_distance ("hold");
// else track the point `standoff` behind the observed sheep's centroid, on
// the line from the goal through it ("drive"); with no sheep in sight, brake
// and hover ("search"). The target velocity gain (target - p) is tracked with
// the capped law a = sat_a((sat_v(v_ref) - v) / tau) of docs/model.md.
#include <algorithm>
#include <array>
#include <cmath>

#include <skyherd/navigator_plugin.hpp>

namespace {

using V3 = std::array<double, 3>;

V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double norm(const V3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
V3 unit_or(const V3& v, const V3& fallback) {
  const double n = norm(v);
  return n > 0 ? V3{v[0] / n, v[1] / n, v[2] / n} : fallback;
}

// The caps: horizontal norm scaled, vertical clamped (agents/caps.cpp).
V3 saturate(V3 x, double max_hor, double max_up, double max_down) {
  const double hor = std::sqrt(x[0] * x[0] + x[1] * x[1]);
  if (hor > max_hor) {
    const double s = max_hor / hor;
    x[0] *= s;
    x[1] *= s;
  }
  x[2] = std::clamp(x[2], -max_down, max_up);
  return x;
}

class CentroidNavigator {
 public:
  CentroidNavigator(const skyherd_scenario_info& info, const skyherd::plugin::Params& p)
      : standoff_(p.number("standoff", 10.0)),
        hold_distance_(p.number("hold_distance", 6.0)),
        gain_(p.number("tracking_gain", 0.5)),
        lim_(info.navigator_limits),
        inv_tau_(1.0 / info.navigator_tau_s),
        min_altitude_(info.altitude_floor_m + info.r_safe_m) {}

  std::array<double, 3> act(const skyherd_observation& o) {
    const V3 p{o.p_m[0], o.p_m[1], o.p_m[2]}, v{o.v_mps[0], o.v_mps[1], o.v_mps[2]};
    const V3 s = saturate(v_ref(o, p), lim_.v_max_hor_mps, lim_.v_max_up_mps, lim_.v_max_down_mps);
    const V3 a{(s[0] - v[0]) * inv_tau_, (s[1] - v[1]) * inv_tau_, (s[2] - v[2]) * inv_tau_};
    return saturate(a, lim_.a_max_hor_mps2, lim_.a_max_up_mps2, lim_.a_max_down_mps2);
  }

  const char* status() const { return mode_; }

 private:
  V3 v_ref(const skyherd_observation& o, const V3& p) {
    const int m = o.n_observed;
    if (m == 0) {
      mode_ = "search";
      return {0, 0, 0};
    }
    double d2 = INFINITY;
    V3 c{0, 0, 0};
    for (int k = 0; k < m; ++k) {
      const V3 q{o.sheep_p_m[3 * k], o.sheep_p_m[3 * k + 1], o.sheep_p_m[3 * k + 2]};
      const V3 d = sub(q, p);
      d2 = std::min(d2, d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    }
    if (std::sqrt(d2) < hold_distance_) {
      mode_ = "hold";
      return {0, 0, 0};
    }
    for (int k = 0; k < m; ++k)
      for (int i = 0; i < 3; ++i) c[i] += o.sheep_p_m[3 * k + i];
    for (int i = 0; i < 3; ++i) c[i] /= static_cast<double>(m);
    const V3 goal{o.goal_m[0], o.goal_m[1], o.goal_m[2]};
    // "Behind" the centroid as seen from the goal; at the goal, the
    // navigator's side; +x when the navigator is there too.
    const V3 u = unit_or(sub(c, goal), unit_or(sub(p, c), V3{1, 0, 0}));
    V3 t{c[0] + standoff_ * u[0], c[1] + standoff_ * u[1], c[2] + standoff_ * u[2]};
    t[2] = std::max(t[2], min_altitude_);
    mode_ = "drive";
    return {gain_ * (t[0] - p[0]), gain_ * (t[1] - p[1]), gain_ * (t[2] - p[2])};
  }

  double standoff_, hold_distance_, gain_;
  skyherd_limits lim_;
  double inv_tau_, min_altitude_;
  const char* mode_ = "search";
};

}  // namespace

SKYHERD_NAVIGATOR_PLUGIN(CentroidNavigator, "centroid_plugin")
