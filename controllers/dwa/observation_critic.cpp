#include <algorithm>

#include "controllers/dwa/critics.hpp"

namespace skyherd {

double ObservationCritic::score(const PlanContext& ctx, const Rollout& r) const {
  if (r.n_sheep == 0) return 0;
  const double d_min = r.nav_sheep_min_m[r.n_steps];
  return violation_cost(std::max(0.0, d_min - (ctx.sensing_radius_m - p_.beta_m)));
}

}  // namespace skyherd
