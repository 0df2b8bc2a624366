#include "agents/caps.hpp"

#include <algorithm>
#include <cmath>

namespace skyherd {

namespace {

// sqrt(x^2 + y^2) without std::hypot's overflow care: speeds and
// accelerations are far from 1e154, and std::hypot cost a quarter of a run.
inline double norm2(double x, double y) { return std::sqrt(x * x + y * y); }

// Scales the horizontal part of x to norm at most max_hor and clamps z.
Vec3 saturate(const Vec3& x, double max_hor, double max_up, double max_down) {
  Vec3 out = x;
  const double hor = norm2(x.x(), x.y());
  if (hor > max_hor) {
    const double s = max_hor / hor;
    out.x() *= s;
    out.y() *= s;
  }
  out.z() = std::clamp(x.z(), -max_down, max_up);
  return out;
}

bool within(const Vec3& x, double max_hor, double max_up, double max_down, double tol) {
  return norm2(x.x(), x.y()) <= max_hor + tol && x.z() <= max_up + tol &&
         x.z() >= -max_down - tol;
}

}  // namespace

Vec3 saturate_velocity(const MotionLimits& lim, const Vec3& v) {
  return saturate(v, lim.v_max_hor_mps, lim.v_max_up_mps, lim.v_max_down_mps);
}

Vec3 saturate_acceleration(const MotionLimits& lim, const Vec3& a) {
  return saturate(a, lim.a_max_hor_mps2, lim.a_max_up_mps2, lim.a_max_down_mps2);
}

Vec3 track_velocity(const MotionLimits& lim, const Vec3& v_ref, const Vec3& v, double tau_s) {
  // Multiplying by 1/tau rather than dividing three times: same law, a third
  // of the divisions in the hottest loop of the navigator's rollouts.
  return saturate_acceleration(lim, (saturate_velocity(lim, v_ref) - v) * (1.0 / tau_s));
}

CappedCommand cap_command(const MotionLimits& lim, const Vec3& v, const Vec3& a, double dt_s) {
  if (acceleration_within_caps(lim, a, kCapTolerance) &&
      velocity_within_caps(lim, v + a * dt_s, kCapTolerance))
    return {a, false};
  const Vec3 a_sat = saturate_acceleration(lim, a);
  return {(saturate_velocity(lim, v + a_sat * dt_s) - v) / dt_s, true};
}

bool velocity_within_caps(const MotionLimits& lim, const Vec3& v, double tol) {
  return within(v, lim.v_max_hor_mps, lim.v_max_up_mps, lim.v_max_down_mps, tol);
}

bool acceleration_within_caps(const MotionLimits& lim, const Vec3& a, double tol) {
  return within(a, lim.a_max_hor_mps2, lim.a_max_up_mps2, lim.a_max_down_mps2, tol);
}

}  // namespace skyherd
