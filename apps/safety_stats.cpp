#include "apps/safety_stats.hpp"

#include <algorithm>

#include "agents/caps.hpp"
#include "core/spatial_grid.hpp"

namespace skyherd {

void SafetyStats::observe(const Scenario& s, const WorldState& st, const std::vector<Vec3>& a) {
  const int nav = st.navigator_index();
  const std::vector<Vec3> sheep(st.p_m.begin(), st.p_m.begin() + st.n_sheep);
  min_sheep_sheep_m = std::min(min_sheep_sheep_m, min_pair_distance(sheep, 4 * s.r_safe_m));
  for (int i = 0; i < st.n_agents(); ++i) {
    if (i != nav) min_navigator_sheep_m = std::min(min_navigator_sheep_m, (st.p_m[i] - st.p_m[nav]).norm());
    min_altitude_m = std::min(min_altitude_m, st.p_m[i].z());
    const MotionLimits& lim = i == nav ? s.navigator.limits : s.sheep.limits;
    if (!velocity_within_caps(lim, st.v_mps[i], kCapToleranceAbs) ||
        !acceleration_within_caps(lim, a[i], kCapToleranceAbs))
      ++cap_violations;
  }
}

}  // namespace skyherd
