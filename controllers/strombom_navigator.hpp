#pragma once
// Strömbom et al. 2014 collect/drive heuristic (baselines.md), in 3D under the
// navigator's caps, on the sheep it observes:
// - drive: target r_a * drive_factor * sqrt(N) behind the centroid, on the
//   line from the goal through the centroid;
// - collect: when the sheep farthest from the centroid is farther than
//   r_a * N^collect_exponent, target r_a * collect_offset_factor behind it,
//   on the line from the centroid through it;
// - hold: brake when within hold_factor * r_a of any sheep.
// The target point is tracked with the capped tracking law
// a = track(gain * (target - p)).
#include "controllers/navigator.hpp"

namespace skyherd {

enum class StrombomMode { None, Drive, Collect, Hold };
const char* strombom_mode_name(StrombomMode m);

struct StrombomTarget {
  StrombomMode mode = StrombomMode::None;
  Vec3 point_m = Vec3::Zero();
};

// Target selection alone (pure, for tests). min_altitude_m keeps the target
// point above the floor.
StrombomTarget strombom_target(const StrombomParams& prm, const Vec3& navigator_p_m,
                               const std::vector<Vec3>& sheep_p_m, const Vec3& goal_m,
                               double min_altitude_m);

class StrombomNavigator : public Navigator {
 public:
  StrombomNavigator(const StrombomParams& prm, const MotionLimits& limits, double tau_s,
                    double min_altitude_m);
  const char* name() const override { return "strombom"; }
  Vec3 act(const NavigatorObservation& obs) override;

 private:
  StrombomParams prm_;
  MotionLimits limits_;
  double tau_s_;
  double min_altitude_m_;
};

}  // namespace skyherd
