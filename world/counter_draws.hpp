#pragma once
// Counter-based random draws: draw j of the stream keyed (seed, stream, a, b,
// step) is a pure function of those six integers (core/rng.hpp's
// derive_seed applied in a chain), so no result depends on the order in which
// agents, pairs or components are evaluated, on the thread count, or on what
// else was drawn before. Nothing is stored between draws.
// It is the pattern of StrombomDraws (agents/strombom_sheep.hpp), with two
// per-stream keys (observer and observed for sensing, agent and an unused 0
// for wind) and Gaussian draws by Box-Muller. Every draw has a fixed slot j,
// so a model that stops using one component does not shift the others.
#include <cmath>
#include <cstdint>

#include "core/rng.hpp"
#include "core/vec.hpp"

namespace skyherd {

class CounterDraws {
 public:
  CounterDraws(std::uint64_t seed, std::uint64_t stream, std::uint64_t a, std::uint64_t b,
               std::int64_t step)
      : base_(derive_seed(
            derive_seed(derive_seed(derive_seed(seed, stream), a), b),
            static_cast<std::uint64_t>(step))) {}

  // Uniform in [0, 1) from the top 53 bits of slot j.
  double uniform(std::uint64_t j) const {
    return static_cast<double>(derive_seed(base_, j) >> 11) * 0x1.0p-53;
  }

  // Two independent standard normals from slots j and j + 1 (Box-Muller).
  // 1 - u is in (0, 1], so the logarithm is finite.
  void normal_pair(std::uint64_t j, double* n0, double* n1) const {
    const double r = std::sqrt(-2.0 * std::log(1.0 - uniform(j)));
    const double phi = 2.0 * kPi * uniform(j + 1);
    *n0 = r * std::cos(phi);
    *n1 = r * std::sin(phi);
  }

 private:
  std::uint64_t base_;
};

}  // namespace skyherd
