#include "agents/observation.hpp"

namespace skyherd {

std::vector<int> sheep_within(const Vec3* p, int n, const Vec3& c, double radius_m) {
  std::vector<int> out;
  const double r2 = radius_m * radius_m;
  for (int i = 0; i < n; ++i)
    if ((p[i] - c).squaredNorm() <= r2) out.push_back(i);
  return out;
}

}  // namespace skyherd
