#include "controllers/dbscan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/spatial_grid.hpp"

namespace skyherd {

namespace {

// Core flags: a point is core when at least min_pts points (itself counted)
// lie within eps of it.
std::vector<char> core_flags(const SpatialGrid& grid, const std::vector<Vec3>& p, double eps_m,
                             int min_pts) {
  const int n = static_cast<int>(p.size());
  std::vector<char> core(n, 1);
  if (min_pts <= 1) return core;  // every point is its own neighbour
  for (int i = 0; i < n; ++i) {
    int count = 0;
    grid.for_each_within(p[i], eps_m, [&](int, double) { ++count; });
    core[i] = count >= min_pts;
  }
  return core;
}

// The lowest-index core point within eps of a non-core point, or -1 (noise).
// The lowest index rather than the nearest so the choice does not hang on
// rounding of nearly equal distances.
int lowest_core_neighbour(const SpatialGrid& grid, const std::vector<Vec3>& p,
                          const std::vector<char>& core, double eps_m, int i) {
  int best = -1;
  grid.for_each_within(p[i], eps_m, [&](int j, double) {
    if (core[j] && (best < 0 || j < best)) best = j;
  });
  return best;
}

// Gives `label` to every unlabelled point density-reachable from the core
// point `seed` (already labelled). Points another cluster already holds keep
// their label: only border points can be reached from two clusters, and the
// earlier (lower) label keeps them.
void expand_cluster(const SpatialGrid& grid, const std::vector<Vec3>& p,
                    const std::vector<char>& core, double eps_m, int seed, int label,
                    std::vector<int>& labels, std::vector<int>& stack) {
  stack.assign(1, seed);
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    grid.for_each_within(p[c], eps_m, [&](int j, double) {
      if (labels[j] != kDbscanNoise) return;
      labels[j] = label;
      if (core[j]) stack.push_back(j);
    });
  }
}

}  // namespace

std::vector<int> dbscan(const std::vector<Vec3>& points_m, double eps_m, int min_pts) {
  if (!(eps_m >= 0) || !std::isfinite(eps_m))
    throw std::invalid_argument("dbscan: eps_m must be finite and >= 0");
  if (min_pts < 1) throw std::invalid_argument("dbscan: min_pts must be >= 1");
  const int n = static_cast<int>(points_m.size());
  std::vector<int> labels(n, kDbscanNoise);
  if (n == 0) return labels;

  // Any positive cell works for radius 0 (coincident points); a zero cell
  // would make the grid's size infinite.
  SpatialGrid grid;
  grid.build(points_m.data(), n, eps_m > 0 ? eps_m : 1.0);
  const std::vector<char> core = core_flags(grid, points_m, eps_m, min_pts);

  // Visiting points in index order and starting each cluster at its first
  // unlabelled member numbers clusters by lowest member index; expanding each
  // cluster completely before the next gives a border point the lowest label
  // that can reach it.
  std::vector<int> stack;
  int next_label = 0;
  for (int i = 0; i < n; ++i) {
    if (labels[i] != kDbscanNoise) continue;
    const int seed = core[i] ? i : lowest_core_neighbour(grid, points_m, core, eps_m, i);
    if (seed < 0) continue;  // noise
    labels[i] = next_label;
    labels[seed] = next_label;  // unlabelled: no cluster reaching i exists yet
    expand_cluster(grid, points_m, core, eps_m, seed, next_label, labels, stack);
    ++next_label;
  }
  return labels;
}

int dbscan_cluster_count(const std::vector<int>& labels) {
  int k = 0;
  for (int l : labels) k = std::max(k, l + 1);
  return k;
}

}  // namespace skyherd
