#pragma once
// Counter-based random draws: draw j of the stream keyed (seed, stream, a, b,
// step) is a pure function of those six integers (core/rng.hpp's
// derive_seed applied in a chain), so no result depends on the order in which
// agents, pairs or components are evaluated, on the thread count, or on what
// else was drawn before. Nothing is stored between draws.
// It is the pattern of StrombomDraws (agents/strombom_sheep.hpp), with two
// per-stream keys (observer and observed for sensing, agent and an unused 0
// for wind) and Gaussian draws (polar method). Every draw has a fixed slot j,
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
  double uniform(std::uint64_t j) const { return to_unit(derive_seed(base_, j)); }

  // Two independent standard normals from slot j, by Marsaglia's polar
  // method: attempt t takes the uniforms of sub-slots (j, 2t) and (j, 2t + 1)
  // (a stream of its own, apart from uniform()'s) until the point falls in
  // the unit disc (probability pi / 4 per attempt). Cheaper than Box-Muller
  // (one logarithm, no sine or cosine) and still a pure function of the keys.
  void normal_pair(std::uint64_t j, double* n0, double* n1) const {
    const std::uint64_t sub = derive_seed(base_ ^ kNormalSalt, j);
    for (std::uint64_t t = 0;; ++t) {
      const double x = 2.0 * to_unit(derive_seed(sub, 2 * t)) - 1.0;
      const double y = 2.0 * to_unit(derive_seed(sub, 2 * t + 1)) - 1.0;
      const double s = x * x + y * y;
      if (s < 1.0 && s > 0.0) {
        const double f = std::sqrt(-2.0 * std::log(s) / s);
        *n0 = x * f;
        *n1 = y * f;
        return;
      }
    }
  }

 private:
  static double to_unit(std::uint64_t x) { return static_cast<double>(x >> 11) * 0x1.0p-53; }
  static constexpr std::uint64_t kNormalSalt = 0x4e4f524d414c0000ULL;  // "NORMAL"
  std::uint64_t base_;
};

}  // namespace skyherd
