#include "controllers/idle_navigator.hpp"

#include "agents/caps.hpp"

namespace skyherd {

IdleNavigator::IdleNavigator(const MotionLimits& limits, double tau_s)
    : limits_(limits), tau_s_(tau_s) {
  status_.mode = "idle";
}

Vec3 IdleNavigator::act(const NavigatorObservation& obs) {
  return track_velocity(limits_, Vec3::Zero(), obs.v_mps, tau_s_);
}

}  // namespace skyherd
