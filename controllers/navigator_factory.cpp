#include "controllers/dwa_navigator.hpp"
#include "controllers/idle_navigator.hpp"
#include "controllers/navigator.hpp"
#include "controllers/strombom_navigator.hpp"

namespace skyherd {

std::unique_ptr<Navigator> make_navigator(const Scenario& s) {
  const NavigatorSpec& nav = s.navigator;
  switch (nav.type) {
    case NavigatorType::Idle:
      return std::make_unique<IdleNavigator>(nav.limits, nav.tau_s);
    case NavigatorType::Strombom:
      // The target stays high enough that the navigator's safety sphere clears the floor.
      return std::make_unique<StrombomNavigator>(nav.strombom, nav.limits, nav.tau_s,
                                                 s.altitude_floor_m + s.r_safe_m);
    case NavigatorType::Dwa:
      return std::make_unique<DwaNavigator>(s);
  }
  return nullptr;
}

}  // namespace skyherd
