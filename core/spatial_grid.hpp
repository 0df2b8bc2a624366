#pragma once
// Uniform grid for fixed-radius neighbour queries over a point set, rebuilt in
// O(N) every step. Written here rather than taken from a library (nanoflann,
// Bullet's broadphase) because the queries are all of one radius, the grid is
// cheaper to rebuild than a tree, it stays free of Bullet (agents/ must not
// depend on the engine), and its visiting order is fixed by cell and index so
// sums over neighbours give the same bits on every run.
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace skyherd {

class SpatialGrid {
 public:
  // Indexes points p[0..n). Cells are at least cell_m wide; they grow when the
  // points are spread so far apart that a dense grid would be too large.
  void build(const Vec3* p, int n, double cell_m);

  // Calls f(j, d2) for every indexed point j with |p_j - q|^2 <= r^2, where
  // Any r works; r <= cell size is cheapest. Order: by cell, then by index.
  template <class F>
  void for_each_within(const Vec3& q, double r, F&& f) const;

  int size() const { return n_; }
  double cell_m() const { return cell_; }

 private:
  int cell_coord(double x, int axis) const;
  const Vec3* p_ = nullptr;
  int n_ = 0;
  double cell_ = 1;
  Vec3 origin_ = Vec3::Zero();
  int dims_[3] = {1, 1, 1};
  std::vector<int> cell_start_;  // size cells+1, into order_
  std::vector<int> order_;       // point indices sorted by cell, then index
};

template <class F>
void SpatialGrid::for_each_within(const Vec3& q, double r, F&& f) const {
  if (n_ == 0) return;
  const double r2 = r * r;
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = cell_coord(q[a] - r, a);
    hi[a] = cell_coord(q[a] + r, a);
  }
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x) {
        const int c = (z * dims_[1] + y) * dims_[0] + x;
        for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const int j = order_[k];
          const double d2 = (p_[j] - q).squaredNorm();
          if (d2 <= r2) f(j, d2);
        }
      }
}

// Smallest distance between two distinct points of p, exact (the grid search
// widens until a pair is found). Returns +inf for fewer than two points.
double min_pair_distance(const std::vector<Vec3>& p, double initial_cell_m);

}  // namespace skyherd
