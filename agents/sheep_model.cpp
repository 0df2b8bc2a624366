#include "agents/sheep_model.hpp"

#include <algorithm>
#include <cmath>

#include "agents/caps.hpp"

namespace skyherd {

namespace {
// Below this many sheep a direct scan beats building the grid.
constexpr int kGridThreshold = 48;
}  // namespace

double smoothed_inflated_distance(double d_m, double r_safe_m, double delta_m) {
  const double h = std::max(d_m - 2.0 * r_safe_m, 0.0);
  return std::sqrt(h * h + delta_m * delta_m);
}

SheepTerms sheep_terms(const SheepModelParams& m, double r_safe_m, const SheepPopulation& pop,
                       int i, const std::vector<int>& seen_sheep, bool sees_navigator) {
  SheepTerms t;
  const Vec3& pi = pop.p_m[i];
  Vec3 sum_p = Vec3::Zero();
  Vec3 sum_v = pop.v_mps[i];  // the alignment mean includes the sheep itself
  for (int j : seen_sheep) {
    const Vec3 r = pi - pop.p_m[j];
    const double d = r.norm();
    sum_p += pop.p_m[j];
    sum_v += pop.v_mps[j];
    if (d > 0) {  // coincident centres have no direction to separate along
      const double dbar = smoothed_inflated_distance(d, r_safe_m, m.delta_m);
      t.sep += (r / d) / (dbar * dbar);
    }
  }
  const double n = static_cast<double>(seen_sheep.size());
  if (!seen_sheep.empty()) t.coh = sum_p / n - pi;  // else p_bar = p_i: zero
  t.ali = sum_v / (n + 1.0 + m.w_v);
  if (sees_navigator && pop.navigator_p_m) {
    const Vec3 r = pi - *pop.navigator_p_m;  // away from the navigator
    const double d = r.norm();
    if (d > 0) {
      const double dbar = smoothed_inflated_distance(d, r_safe_m, m.delta_m);
      t.esc = (r / d) / (dbar * dbar);
    }
  }
  return t;
}

Vec3 reference_velocity(const SheepModelParams& m, const SheepTerms& t) {
  return m.w_coh * t.coh + m.w_sep * t.sep + m.w_ali * t.ali + m.w_esc * t.esc;
}

SheepModel::SheepModel(const SheepModelParams& params, const MotionLimits& limits,
                       double r_safe_m, double sensing_radius_m)
    : params_(params), limits_(limits), r_safe_m_(r_safe_m), sensing_radius_m_(sensing_radius_m) {}

void SheepModel::prepare(const SheepPopulation& pop) {
  use_grid_ = pop.n > kGridThreshold;
  if (use_grid_) grid_.build(pop.p_m, pop.n, sensing_radius_m_);
}

void SheepModel::observe(const SheepPopulation& pop, int i, std::vector<int>* seen,
                         bool* sees_navigator) const {
  seen->clear();
  const Vec3& pi = pop.p_m[i];
  const double r2 = sensing_radius_m_ * sensing_radius_m_;
  if (use_grid_) {
    grid_.for_each_within(pi, sensing_radius_m_, [&](int j, double) {
      if (j != i) seen->push_back(j);
    });
  } else {
    for (int j = 0; j < pop.n; ++j)
      if (j != i && (pop.p_m[j] - pi).squaredNorm() <= r2) seen->push_back(j);
  }
  *sees_navigator =
      pop.navigator_p_m != nullptr && (*pop.navigator_p_m - pi).squaredNorm() <= r2;
}

void SheepModel::accelerations(const SheepPopulation& pop, Vec3* a_out) {
  prepare(pop);
  for (int i = 0; i < pop.n; ++i) {
    bool sees_navigator = false;
    observe(pop, i, &seen_, &sees_navigator);
    const SheepTerms t = sheep_terms(params_, r_safe_m_, pop, i, seen_, sees_navigator);
    a_out[i] = track_velocity(limits_, reference_velocity(params_, t), pop.v_mps[i], params_.tau_s);
  }
}

}  // namespace skyherd
