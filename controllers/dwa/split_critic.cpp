#include <algorithm>
#include <cmath>

#include "controllers/dwa/critics.hpp"

namespace skyherd {

double SplitCritic::step_cost(const PlanContext& ctx, const Rollout& r, int step) const {
  const Vec3& nav = r.nav_p_m[step];
  double sum = 0;
  for (int i : ctx.target) {
    const Vec3& p = r.sheep(step, i);
    const Vec3 to_nav = nav - p, to_goal = ctx.goal_m - p;
    // b: only in front of the sheep (between it and its goal) counts; a
    // navigator behind it adds exactly nothing, so skip the rest.
    const double front = to_nav.dot(to_goal);
    if (front <= 0) continue;
    const double d = to_nav.norm(), dg = to_goal.norm();
    const double b = shape_power(front / (d * dg), p_.kappa_b);
    // w: close passes matter; xi: sheep already at the goal no longer matter.
    const double w = std::exp(-(d * d) / (p_.sigma_w_m * p_.sigma_w_m));
    const double xi = std::min(1.0, dg / p_.d_xi_m);
    sum += w * b * xi;
  }
  return sum / static_cast<double>(ctx.target.size());
}

double SplitCritic::score(const PlanContext& ctx, const Rollout& r) const {
  if (ctx.target.empty() || r.n_steps == 0) return 0;
  double total = 0;
  for (int j = 1; j <= r.n_steps; ++j) total += step_cost(ctx, r, j);
  return total / r.n_steps;
}

}  // namespace skyherd
