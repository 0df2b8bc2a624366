#include "controllers/strombom_navigator.hpp"

#include <algorithm>
#include <cmath>

#include "agents/caps.hpp"
#include "agents/strombom_sheep.hpp"

namespace skyherd {

const char* strombom_mode_name(StrombomMode m) {
  switch (m) {
    case StrombomMode::Drive: return "drive";
    case StrombomMode::Collect: return "collect";
    case StrombomMode::Hold: return "hold";
    case StrombomMode::None: break;
  }
  return "search";
}

namespace {

Vec3 unit_or(const Vec3& v, const Vec3& fallback) {
  const double n = v.norm();
  return n > 0 ? Vec3(v / n) : fallback;
}

Vec3 centroid(const std::vector<Vec3>& p) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& x : p) c += x;
  return c / static_cast<double>(p.size());
}

}  // namespace

StrombomTarget strombom_target(const StrombomParams& prm, const Vec3& nav_p,
                               const std::vector<Vec3>& sheep, const Vec3& goal,
                               double min_altitude_m) {
  StrombomTarget out;
  if (sheep.empty()) return out;
  const double n = static_cast<double>(sheep.size());
  double nearest = INFINITY;
  for (const Vec3& x : sheep) nearest = std::min(nearest, (x - nav_p).norm());
  const Vec3 gcm = centroid(sheep);
  if (nearest < prm.hold_factor * prm.r_a_m) {
    out.mode = StrombomMode::Hold;
    out.point_m = nav_p;
    return out;
  }
  int far = 0;
  double far_d = -1;
  for (int i = 0; i < static_cast<int>(sheep.size()); ++i) {
    const double d = (sheep[i] - gcm).norm();
    if (d > far_d) far_d = d, far = i;  // first of equals: deterministic
  }
  // When the goal coincides with the centroid any side is "behind": use the
  // navigator's own side so it does not cross the flock.
  const Vec3 away_from_goal = unit_or(gcm - goal, unit_or(nav_p - gcm, Vec3::UnitX()));
  if (far_d > prm.r_a_m * std::pow(n, prm.collect_exponent)) {
    out.mode = StrombomMode::Collect;
    out.point_m = sheep[far] + prm.r_a_m * prm.collect_offset_factor *
                                   unit_or(sheep[far] - gcm, away_from_goal);
  } else {
    out.mode = StrombomMode::Drive;
    out.point_m = gcm + prm.r_a_m * prm.drive_factor * std::sqrt(n) * away_from_goal;
  }
  out.point_m.z() = std::max(out.point_m.z(), min_altitude_m);
  return out;
}

StrombomNavigator::StrombomNavigator(const StrombomParams& prm, const MotionLimits& limits,
                                     double tau_s, double min_altitude_m,
                                     const StrombomStepping& stepping)
    : prm_(prm),
      limits_(limits),
      tau_s_(tau_s),
      min_altitude_m_(min_altitude_m),
      stepping_(stepping) {
  stepping_.period_steps = std::max(1, stepping_.period_steps);
}

Vec3 StrombomNavigator::act(const NavigatorObservation& obs) {
  const bool fixed = prm_.step_mode == StrombomStepMode::FixedStep;
  if (fixed && decided_ && obs.step % stepping_.period_steps != 0)
    return track_velocity(limits_, held_v_ref_, obs.v_mps, tau_s_);
  const StrombomTarget t =
      strombom_target(prm_, obs.p_m, obs.sheep_p_m, obs.goal_m, min_altitude_m_);
  status_.mode = strombom_mode_name(t.mode);
  Vec3 v_ref = Vec3::Zero();  // hold and search: brake and hover
  const bool moving = t.mode == StrombomMode::Drive || t.mode == StrombomMode::Collect;
  if (moving && !fixed) v_ref = prm_.tracking_gain_per_s * (t.point_m - obs.p_m);
  if (moving && fixed) {
    Vec3 to = t.point_m - obs.p_m;
    if (stepping_.planar) to.z() = 0;
    const double dist = to.norm();
    const std::int64_t m = obs.step / stepping_.period_steps;  // the Strömbom step number
    const Vec3 eps =
        StrombomDraws(stepping_.seed, kStrombomNavigatorStream, m).unit(stepping_.planar);
    Vec3 dir = unit_or_zero(unit_or_zero(to) + prm_.noise * eps);
    if (stepping_.planar) dir = unit_or_zero(Vec3(dir.x(), dir.y(), 0.0));
    const double T = stepping_.period_steps * stepping_.dt_s;
    v_ref = std::min(prm_.delta_s_m, dist) / T * dir;
  }
  if (fixed) {
    held_v_ref_ = v_ref;
    decided_ = true;
  }
  return track_velocity(limits_, v_ref, obs.v_mps, tau_s_);
}

}  // namespace skyherd
