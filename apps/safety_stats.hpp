#pragma once
// Per-run safety figures for summary.json, accumulated over every step:
// minimum sheep-sheep and navigator-sheep centre distances, minimum altitude,
// and cap violations (an agent at a step whose velocity or acceleration
// exceeds its caps by more than kCapToleranceAbs).
#include <cstdint>
#include <limits>
#include <vector>

#include "core/scenario.hpp"
#include "core/state.hpp"

namespace skyherd {

// Rounding allowance for cap checks [m/s, m/s^2]: the caps hold by
// construction, up to a few ulps of the values involved.
inline constexpr double kCapToleranceAbs = 1e-9;

struct SafetyStats {
  double min_sheep_sheep_m = std::numeric_limits<double>::infinity();
  double min_navigator_sheep_m = std::numeric_limits<double>::infinity();
  double min_altitude_m = std::numeric_limits<double>::infinity();
  std::int64_t cap_violations = 0;

  void observe(const Scenario& s, const WorldState& st, const std::vector<Vec3>& a_mps2);
};

}  // namespace skyherd
