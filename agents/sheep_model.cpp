#include "agents/sheep_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "agents/caps.hpp"

namespace skyherd {

namespace {
// Below this many sheep a direct scan beats building the grid.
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
  use_grid_ = pop.n > kSheepGridThreshold;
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
  nearest_.resize(pop.active());
  accelerations_of(pop, nullptr, a_out, nearest_.data());
  if (!min_pair_m) return;
  // Every pair with an active member is some active sheep's neighbour.
  double m = std::numeric_limits<double>::infinity();
  for (double d : nearest_) m = std::min(m, d);
  *min_pair_m = m;
}

// Sheep i and a run of partners js[0..m): each pair within R_s has its terms
// computed once and given to each side whose acceleration is wanted. This is
// the innermost loop of every rollout: the partners within reach are found
// first, their repulsion weights computed in a loop the compiler vectorises,
// and the sums of i stay in registers for the run.
void SheepModel::add_partners(const SheepPopulation& pop, int i, const int* js, int m) {
  const double r2 = sensing_radius_m_ * sensing_radius_m_;
  const Vec3 pi = pop.p_m[i];
  const bool want_i = want_[i] != 0;
  if (static_cast<int>(near_j_.size()) < m) {
    near_j_.resize(m);
    near_d2_.resize(m);
    near_w_.resize(m);
  }
  int* nj = near_j_.data();
  double* nd2 = near_d2_.data();
  double* nw = near_w_.data();
  // Branch-free: whether a partner is within R_s is a coin toss for the
  // branch predictor, and a mispredicted branch costs more than the test.
  int c = 0;
  for (int k = 0; k < m; ++k) {
    const int j = js[k];
    const double d2 = (pi - pop.p_m[j]).squaredNorm();
    nj[c] = j;
    nd2[c] = d2;
    c += static_cast<int>((d2 <= r2) & (want_i | (want_[j] != 0)));
  }
  const double r_safe = r_safe_m_, delta = params_.delta_m;
  // Branch-free, so that it vectorises (coincident centres give inf here).
  for (int k = 0; k < c; ++k) nw[k] = repulsion_weight(std::sqrt(nd2[k]), r_safe, delta);
  Sums s;  // of i over this run
  for (int k = 0; k < c; ++k) {
    const int j = nj[k];
    // Coincident centres have no direction to separate along.
    const Vec3 rep = nd2[k] > 0 ? Vec3((pi - pop.p_m[j]) * nw[k]) : Vec3::Zero();
    if (want_i) {
      s.p += pop.p_m[j];
      s.v += pop.v_mps[j];
      s.sep += rep;
      s.near2 = std::min(s.near2, nd2[k]);
    }
    if (want_[j]) {
      Sums& t = sums_[j];
      t.p += pi;
      t.v += pop.v_mps[i];
      t.sep -= rep;
      ++t.count;
      t.near2 = std::min(t.near2, nd2[k]);
    }
  }
  if (!want_i || c == 0) return;
  Sums& t = sums_[i];
  t.p += s.p;
  t.v += s.v;
  t.sep += s.sep;
  t.count += c;
  t.near2 = std::min(t.near2, s.near2);
}

void SheepModel::accelerations_of(const SheepPopulation& pop, const std::uint8_t* need,
                                  Vec3* a_out, double* nearest_m) {
  const int n = pop.n, na = pop.active();
  want_.assign(n, 0);
  sums_.resize(n);
  for (int i = 0; i < na; ++i)
    if (!need || need[i]) {
      want_[i] = 1;
      sums_[i] = Sums{};  // the others' sums are never read
    }
  prepare(pop);
  // Each pair once, in an order fixed by the positions alone, so a sheep's
  // sums do not depend on which other sheep are wanted.
  const auto run = [&](int i, const int* js, int m) { add_partners(pop, i, js, m); };
  if (use_grid_) {
    grid_.for_each_point_partners(want_.data(), run);
  } else {
    if (static_cast<int>(all_.size()) < n) {
      all_.resize(n);
      for (int k = 0; k < n; ++k) all_[k] = k;
    }
    for (int i = 0; i + 1 < n; ++i) run(i, all_.data() + i + 1, n - i - 1);
  }
  const double r2 = sensing_radius_m_ * sensing_radius_m_;
  for (int i = 0; i < na; ++i) {
    if (!want_[i]) continue;
    const bool sees_navigator =
        pop.navigator_p_m != nullptr && (*pop.navigator_p_m - pop.p_m[i]).squaredNorm() <= r2;
    const Sums& u = sums_[i];
    SheepTerms t = terms_from_sums(params_, pop.p_m[i], pop.v_mps[i], u.p, u.v, u.sep, u.count);
    t.esc = evasion(params_, r_safe_m_, pop, i, sees_navigator);
    a_out[i] = finish(pop, i, t);
    nearest_m[i] = std::sqrt(u.near2);
  }
}

}  // namespace skyherd
