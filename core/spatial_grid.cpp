#include "core/spatial_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skyherd {

void SpatialGrid::build(const Vec3* p, int n, double cell_m) {
  p_ = p;
  n_ = n;
  if (n == 0) {
    dims_[0] = dims_[1] = dims_[2] = 1;
    cell_start_.assign(2, 0);
    cell_of_.clear();
    order_.clear();
    return;
  }
  Vec3 lo = p[0], hi = p[0];
  for (int i = 1; i < n; ++i) {
    lo = lo.cwiseMin(p[i]);
    hi = hi.cwiseMax(p[i]);
  }
  // Keep the dense grid at most ~8 cells per point (plus a small floor).
  const double max_cells = 8.0 * n + 64.0;
  // A hair wider than asked, so that two points within cell_m of each other
  // land in adjacent cells whatever the rounding of their cell coordinates.
  cell_ = cell_m * (1 + 1e-9);
  const Vec3 extent = hi - lo;
  origin_ = lo;
  if (!extent.allFinite()) {
    // Non-finite points (a run about to stop on them): one cell holds all.
    cell_ = std::numeric_limits<double>::infinity();
    inv_cell_ = 0;
    dims_[0] = dims_[1] = dims_[2] = 1;
  } else {
    for (;;) {
      double cells = 1;
      for (int a = 0; a < 3; ++a) cells *= std::floor(extent[a] / cell_) + 1;
      if (cells <= max_cells) break;
      cell_ *= 1.5;
    }
    inv_cell_ = 1.0 / cell_;
    for (int a = 0; a < 3; ++a) dims_[a] = static_cast<int>(std::floor(extent[a] / cell_)) + 1;
  }
  const int n_cells = dims_[0] * dims_[1] * dims_[2];
  cell_start_.assign(n_cells + 1, 0);
  cell_of_.resize(n);
  for (int i = 0; i < n; ++i) {
    const int c = cell_index(p[i]);
    cell_of_[i] = c;
    ++cell_start_[c + 1];
  }
  for (int c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  order_.resize(n);
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < n; ++i) order_[fill_[cell_of_[i]]++] = i;  // stable: by index
}

double min_pair_distance(const std::vector<Vec3>& p, double initial_cell_m) {
  const int n = static_cast<int>(p.size());
  if (n < 2) return std::numeric_limits<double>::infinity();
  SpatialGrid grid;
  for (double r = initial_cell_m;; r *= 2) {
    grid.build(p.data(), n, r);
    double best2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i)
      grid.for_each_within(p[i], r, [&](int j, double d2) {
        if (j != i && d2 < best2) best2 = d2;
      });
    if (best2 <= r * r) return std::sqrt(best2);
  }
}

}  // namespace skyherd
