#include "agents/sheep_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

// Evasion of sheep i from the navigator it sees (zero when unseen).
static Vec3 evasion(const SheepModelParams& m, double r_safe_m, const SheepPopulation& pop, int i,
                    bool sees_navigator) {
  if (!sees_navigator || !pop.navigator_p_m) return Vec3::Zero();
  const Vec3 r = pop.p_m[i] - *pop.navigator_p_m;  // away from the navigator
  const double d = r.norm();
  return d > 0 ? repulsion(r, d, r_safe_m, m.delta_m) : Vec3::Zero();
}

// The terms from the sums over the seen sheep: cohesion towards their mean,
// alignment over them, the sheep itself and w_v resting virtual neighbours.
static SheepTerms terms_from_sums(const SheepModelParams& m, const Vec3& pi, const Vec3& vi,
                                  const Vec3& sum_p, const Vec3& sum_v, const Vec3& sep,
                                  int count) {
  SheepTerms t;
  const double n = static_cast<double>(count);
  if (count > 0) t.coh = sum_p / n - pi;  // else p_bar = p_i: zero
  t.sep = sep;
  t.ali = (vi + sum_v) / (n + 1.0 + m.w_v);
  return t;
}

SheepTerms sheep_terms(const SheepModelParams& m, double r_safe_m, const SheepPopulation& pop,
                       int i, const std::vector<int>& seen_sheep, bool sees_navigator) {
  const Vec3& pi = pop.p_m[i];
  Vec3 sum_p = Vec3::Zero(), sum_v = Vec3::Zero(), sep = Vec3::Zero();
  for (int j : seen_sheep) {
    const Vec3 r = pi - pop.p_m[j];
    const double d = r.norm();
    sum_p += pop.p_m[j];
    sum_v += pop.v_mps[j];
    // Coincident centres have no direction to separate along.
    if (d > 0) sep += repulsion(r, d, r_safe_m, m.delta_m);
  }
  SheepTerms t = terms_from_sums(m, pi, pop.v_mps[i], sum_p, sum_v, sep,
                                 static_cast<int>(seen_sheep.size()));
  t.esc = evasion(m, r_safe_m, pop, i, sees_navigator);
  return t;
}

Vec3 reference_velocity(const SheepModelParams& m, const SheepTerms& t, bool alignment) {
  if (!alignment) return m.w_coh * t.coh + m.w_sep * t.sep + m.w_esc * t.esc;
  return m.w_coh * t.coh + m.w_sep * t.sep + m.w_ali * t.ali + m.w_esc * t.esc;
}

SheepModel::SheepModel(const SheepModelParams& params, const MotionLimits& limits,
                       double r_safe_m, double sensing_radius_m, bool alignment)
    : params_(params),
      alignment_(alignment),
      limits_(limits),
      r_safe_m_(r_safe_m),
      sensing_radius_m_(sensing_radius_m) {}

std::unique_ptr<SheepBehaviour> SheepModel::clone() const {
  return std::make_unique<SheepModel>(*this);
}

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

Vec3 SheepModel::finish(const SheepPopulation& pop, int i, const SheepTerms& t) const {
  return track_velocity(limits_, reference_velocity(params_, t, alignment_), pop.v_mps[i],
                        params_.tau_s);
}

void SheepModel::accelerations(const SheepPopulation& pop, Vec3* a_out, double* min_pair_m) {
  prepare(pop);
  if (use_grid_)
    accelerations_grid(pop, a_out, min_pair_m);
  else
    accelerations_direct(pop, a_out, min_pair_m);
}

void SheepModel::accelerations_grid(const SheepPopulation& pop, Vec3* a_out, double* min_pair_m) {
  double min_d2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < pop.active(); ++i) {
    bool sees_navigator = false;
    observe(pop, i, &seen_, &sees_navigator);
    if (min_pair_m)
      for (int j : seen_) min_d2 = std::min(min_d2, (pop.p_m[j] - pop.p_m[i]).squaredNorm());
    a_out[i] = finish(pop, i, sheep_terms(params_, r_safe_m_, pop, i, seen_, sees_navigator));
  }
  if (min_pair_m) *min_pair_m = std::sqrt(min_d2);
}

// Small populations: each pair once, its repulsion added to one sheep and
// subtracted from the other (the navigator's rollouts spend their time here).
void SheepModel::accelerations_direct(const SheepPopulation& pop, Vec3* a_out,
                                      double* min_pair_m) {
  const int n = pop.n, na = pop.active();
  const double r2 = sensing_radius_m_ * sensing_radius_m_;
  sum_p_.assign(na, Vec3::Zero());
  sum_v_.assign(na, Vec3::Zero());
  sep_.assign(na, Vec3::Zero());
  count_.assign(na, 0);
  double min_d2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < na; ++i) {
    const Vec3 pi = pop.p_m[i];
    for (int j = i + 1; j < n; ++j) {
      const Vec3 r = pi - pop.p_m[j];
      const double d2 = r.squaredNorm();
      if (d2 > r2) continue;
      min_d2 = std::min(min_d2, d2);
      const double d = std::sqrt(d2);
      const Vec3 rep = d > 0 ? repulsion(r, d, r_safe_m_, params_.delta_m) : Vec3::Zero();
      sum_p_[i] += pop.p_m[j];
      sum_v_[i] += pop.v_mps[j];
      sep_[i] += rep;
      ++count_[i];
      if (j < na) {  // a coasting sheep gets no acceleration
        sum_p_[j] += pi;
        sum_v_[j] += pop.v_mps[i];
        sep_[j] -= rep;
        ++count_[j];
      }
    }
  }
  for (int i = 0; i < na; ++i) {
    const bool sees_navigator =
        pop.navigator_p_m != nullptr && (*pop.navigator_p_m - pop.p_m[i]).squaredNorm() <= r2;
    SheepTerms t = terms_from_sums(params_, pop.p_m[i], pop.v_mps[i], sum_p_[i], sum_v_[i],
                                   sep_[i], count_[i]);
    t.esc = evasion(params_, r_safe_m_, pop, i, sees_navigator);
    a_out[i] = finish(pop, i, t);
  }
  if (min_pair_m) *min_pair_m = std::sqrt(min_d2);
}

}  // namespace skyherd
