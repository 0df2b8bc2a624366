#pragma once
// Points hashed into cubic cells for "is any earlier point closer than r?"
// checks while points are added one by one (placement rejection sampling and
// the initial-overlap check). Private to scenarios/. Cell indices are clamped
// to the int64 range, which keeps far-out coordinates correct (clamped points
// only share cells), and the ordered map keeps every query deterministic.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "core/vec.hpp"

namespace skyherd {

class PointIndex {
 public:
  // cell_m > 0: queries of radius <= cell_m look at the 27 cells around.
  explicit PointIndex(double cell_m) : cell_(cell_m) {}

  void add(const Vec3& p) {
    cells_[key(p)].push_back(static_cast<int>(points_.size()));
    points_.push_back(p);
  }

  // Index of the lowest-indexed point closer than r (< r, r <= cell), or -1.
  int first_closer_than(const Vec3& q, double r) const {
    const Key k = key(q);
    int best = -1;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == cells_.end()) continue;
          for (int j : it->second)
            if ((points_[j] - q).squaredNorm() < r * r && (best < 0 || j < best)) best = j;
        }
    return best;
  }

  // Calls f(j) for every point j in the 27 cells around q (every point
  // within cell_m of q, and some farther), in no particular order.
  template <class F>
  void for_each_near(const Vec3& q, F&& f) const {
    const Key k = key(q);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == cells_.end()) continue;
          for (int j : it->second) f(j);
        }
  }

  const std::vector<Vec3>& points() const { return points_; }

 private:
  using Key = std::array<std::int64_t, 3>;
  static constexpr double kLimit = 4.0e18;  // well inside int64

  Key key(const Vec3& p) const {
    Key k;
    for (int a = 0; a < 3; ++a)
      k[a] = static_cast<std::int64_t>(std::clamp(std::floor(p[a] / cell_), -kLimit, kLimit));
    return k;
  }

  double cell_;
  std::vector<Vec3> points_;
  std::map<Key, std::vector<int>> cells_;
};

}  // namespace skyherd
