#pragma once
// Hovers: brakes to zero velocity and stays. For tests of the sheep model
// alone.
#include "controllers/navigator.hpp"

namespace skyherd {

class IdleNavigator : public Navigator {
 public:
  IdleNavigator(const MotionLimits& limits, double tau_s);
  const char* name() const override { return "idle"; }
  Vec3 act(const NavigatorObservation& obs) override;

 private:
  MotionLimits limits_;
  double tau_s_;
};

}  // namespace skyherd
