#include "core/scenario.hpp"

#include <cmath>

namespace skyherd {

std::int64_t Scenario::max_steps() const {
  // The small tolerance keeps 200 / 0.06 from losing its last step to rounding.
  return static_cast<std::int64_t>(std::floor(duration_s / dt_s + 1e-9));
}

}  // namespace skyherd
