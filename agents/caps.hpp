#pragma once
// The motion caps of eqs. (sheep) and (dog), one implementation for sheep and
// navigator: horizontal vectors are saturated in norm (direction kept),
// vertical components clamped to [-down, up].
#include "core/limits.hpp"
#include "core/vec.hpp"

namespace skyherd {

Vec3 saturate_velocity(const MotionLimits& lim, const Vec3& v_mps);
Vec3 saturate_acceleration(const MotionLimits& lim, const Vec3& a_mps2);

// The velocity-tracking law a = sat_a((sat_v(v_ref) - v) / tau), tau >= dt.
// With v(k) within the velocity caps, v(k+1) = v + a dt is too: it is a convex
// combination of v and sat_v(v_ref) per horizontal plane and vertical axis
// (docs/model.md gives the argument).
Vec3 track_velocity(const MotionLimits& lim, const Vec3& v_ref_mps, const Vec3& v_mps,
                    double tau_s);

// The tick's cap stage for a commanded acceleration (built-in navigators and
// external controllers alike): the acceleration applied at velocity v for one
// step of dt. A command within the acceleration caps whose v + a dt is within
// the velocity caps (both up to kCapTolerance, for rounding) passes unchanged,
// bit for bit; any other is saturated: first to the acceleration caps, then
// cut where v + a dt would leave the velocity caps (projecting v + a dt onto
// them moves it by at most |a dt| per plane and axis, so the result stays
// within the acceleration caps; docs/model.md, "The cap stage").
inline constexpr double kCapTolerance = 1e-9;
struct CappedCommand {
  Vec3 a_mps2 = Vec3::Zero();
  bool saturated = false;  // the command was outside the caps and was changed
};
CappedCommand cap_command(const MotionLimits& lim, const Vec3& v_mps, const Vec3& a_mps2,
                          double dt_s);

// Cap checks with an absolute tolerance (for rounding), used by the run's
// violation count and by tests.
bool velocity_within_caps(const MotionLimits& lim, const Vec3& v_mps, double tol);
bool acceleration_within_caps(const MotionLimits& lim, const Vec3& a_mps2, double tol);

}  // namespace skyherd
