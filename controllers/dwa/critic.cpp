#include "controllers/dwa/critic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skyherd {

Vec3 target_centroid(const PlanContext& ctx, const Rollout& r, int step) {
  Vec3 c = Vec3::Zero();
  for (int i : ctx.target) c += r.sheep(step, i);
  return ctx.target.empty() ? c : Vec3(c / static_cast<double>(ctx.target.size()));
}

Vec3 target_mean_velocity_end(const PlanContext& ctx, const Rollout& r) {
  Vec3 v = Vec3::Zero();
  for (int i : ctx.target) v += r.sheep_v_end_mps[i];
  return ctx.target.empty() ? v : Vec3(v / static_cast<double>(ctx.target.size()));
}

double target_radius(const PlanContext& ctx, const Rollout& r, int step, const Vec3& centroid) {
  double rho = 0;
  for (int i : ctx.target) rho = std::max(rho, (r.sheep(step, i) - centroid).norm());
  return rho;
}

double nearest_target_distance(const PlanContext& ctx, const Rollout& r, int step) {
  double d = std::numeric_limits<double>::infinity();
  for (int i : ctx.target) d = std::min(d, (r.sheep(step, i) - r.nav_p_m[step]).norm());
  return d;
}

}  // namespace skyherd
