#pragma once
// Seeded random numbers with the same bits on every platform: std::mt19937_64
// is fully specified by the standard, but the std:: distributions are not, so
// the mappings to [0,1) and to normals are written here.
#include <cstdint>
#include <random>

#include "core/vec.hpp"

namespace skyherd {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1) from the top 53 bits.
  double uniform();
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform in the ball of the given radius (rejection from the cube).
  Vec3 in_ball(double radius);

 private:
  std::mt19937_64 engine_;
};

// Derives an independent seed from a base seed and a key (splitmix64 over the
// key's bytes); used so sub-streams do not depend on draw order elsewhere.
std::uint64_t derive_seed(std::uint64_t base, std::uint64_t key);

}  // namespace skyherd
