#include <algorithm>
#include <cmath>

#include "controllers/dwa/critics.hpp"

namespace skyherd {

double VelocityCritic::score(const PlanContext& ctx, const Rollout& r) const {
  if (ctx.target.empty()) return 0;
  const int T = r.n_steps;
  const Vec3 c = target_centroid(ctx, r, T);
  const Vec3 to_goal = ctx.goal_m - c;
  const double dist = to_goal.norm();
  const Vec3 vbar = target_mean_velocity_end(ctx, r);
  const double speed = vbar.norm();
  if (dist == 0 || speed == 0) return 0;  // no heading to judge
  const Vec3 u = to_goal / dist;
  // gamma: 1 heading straight at the goal, 0 at phi_max and beyond.
  const double cos_max = std::cos(p_.phi_max_deg * M_PI / 180.0);
  const double cos_phi = vbar.dot(u) / speed;
  const double gamma = cos_max < 1 ? std::max(0.0, (cos_phi - cos_max) / (1.0 - cos_max)) : 0.0;
  // v_scale: speed towards the goal as a fraction of the sheep's cap.
  const double v_scale = std::clamp(vbar.dot(u) / ctx.sheep_v_max_hor_mps, 0.0, 1.0);
  // eta: fades within d_eta of the goal so the navigator does not overshoot.
  const double eta = std::min(1.0, dist / p_.d_eta_m);
  return -gamma * v_scale * eta;
}

}  // namespace skyherd
