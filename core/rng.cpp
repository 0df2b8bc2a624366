#include "core/rng.hpp"

namespace skyherd {

double Rng::uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

Vec3 Rng::in_ball(double radius) {
  for (;;) {
    // Named draws: the order of evaluation of constructor arguments is unspecified.
    const double x = uniform(-1, 1);
    const double y = uniform(-1, 1);
    const double z = uniform(-1, 1);
    const Vec3 u(x, y, z);
    if (u.squaredNorm() <= 1.0) return radius * u;
  }
}

static std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t derive_seed(std::uint64_t base, std::uint64_t key) {
  return splitmix64(splitmix64(base) ^ key);
}

}  // namespace skyherd
