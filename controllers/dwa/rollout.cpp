#include "controllers/dwa/rollout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/integrator.hpp"

namespace skyherd {

InternalModel::InternalModel(const SheepBehaviour& sheep_model, const RolloutConfig& cfg)
    : sheep_(sheep_model.clone()), cfg_(cfg) {}

InternalModel::InternalModel(const InternalModel& o)
    : sheep_(o.sheep_->clone()), cfg_(o.cfg_), p_(o.p_), v_(o.v_), a_(o.a_) {}

namespace {

void record_step(int j, const Vec3& nav_p, const std::vector<Vec3>& p, Rollout* out) {
  const int n = out->n_sheep;
  out->nav_p_m[j] = nav_p;
  double near2 = std::numeric_limits<double>::infinity();
  double low = nav_p.z();
  for (int i = 0; i < n; ++i) {
    out->sheep_p_m[j * n + i] = p[i];
    near2 = std::min(near2, (p[i] - nav_p).squaredNorm());
    low = std::min(low, p[i].z());
  }
  out->nav_sheep_min_m[j] = std::sqrt(near2);
  out->min_altitude_m[j] = low;
}

}  // namespace

void InternalModel::roll_out(const PredictionStart& start, const Candidate& c, Rollout* out) {
  const int n = static_cast<int>(start.sheep_p_m.size());
  const int H = cfg_.horizon_steps;
  const double dt = cfg_.dt_pred_s;
  out->n_sheep = n;
  out->n_steps = H;
  out->nav_p_m.resize(H + 1);
  out->nav_a_mps2.resize(H);
  out->sheep_p_m.resize(static_cast<size_t>(H + 1) * n);
  out->nav_sheep_min_m.resize(H + 1);
  out->min_altitude_m.resize(H + 1);
  out->min_sheep_pair_m = std::numeric_limits<double>::infinity();
  p_ = start.sheep_p_m;
  v_ = start.sheep_v_mps;
  a_.assign(n, Vec3::Zero());  // coasting sheep keep a = 0
  Vec3 nav_p = start.nav_p_m, nav_v = start.nav_v_mps;

  for (int j = 0;; ++j) {
    record_step(j, nav_p, p_, out);
    // The same call the world makes; it also gives the closest sheep pair.
    // Step j: a model with its own clock restarts its state at j = 0.
    double min_pair = std::numeric_limits<double>::infinity();
    const SheepPopulation pop{p_.data(), v_.data(), n, &nav_p, start.n_active, nullptr, j};
    sheep_->accelerations(pop, a_.data(), &min_pair);
    out->min_sheep_pair_m = std::min(out->min_sheep_pair_m, min_pair);
    if (j == H) break;
    const Vec3 nav_a = candidate_acceleration(c, j * dt, nav_v, cfg_.nav_limits, dt);
    out->nav_a_mps2[j] = nav_a;
    euler_step(&nav_p, &nav_v, nav_a, dt);
    for (int i = 0; i < n; ++i) euler_step(&p_[i], &v_[i], a_[i], dt);
  }
  out->nav_v_end_mps = nav_v;
  out->sheep_v_end_mps = v_;

  // Infeasible: any two agents closer than 2 r_indiv, or anything below the
  // hard floor, at a predicted step (step 0 is the present, common to all).
  const double contact = 2.0 * cfg_.r_indiv_m;
  out->feasible = true;
  out->infeasible_reason.clear();
  for (int j = 1; j <= H; ++j) {
    if (out->nav_sheep_min_m[j] < contact) {
      out->feasible = false;
      out->infeasible_reason = "collision";
      return;
    }
    if (out->min_altitude_m[j] < cfg_.altitude_floor_m) {
      out->feasible = false;
      out->infeasible_reason = "altitude";
      return;
    }
  }
  if (out->min_sheep_pair_m < contact) {
    out->feasible = false;
    out->infeasible_reason = "collision";
  }
}

}  // namespace skyherd
