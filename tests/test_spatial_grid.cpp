// The uniform grid's queries against brute force: every pair within the
// radius exactly once, flags, and grids whose cells had to grow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "core/rng.hpp"
#include "core/spatial_grid.hpp"

namespace skyherd {
namespace {

std::vector<Vec3> random_points(int n, double half_width_m, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec3> p(n);
  for (Vec3& q : p)
    q = Vec3(rng.uniform(-half_width_m, half_width_m), rng.uniform(-half_width_m, half_width_m),
             rng.uniform(0, half_width_m));
  return p;
}

// Pairs (i < j) within r, with the number of times the grid gave each one.
std::map<std::pair<int, int>, int> grid_pairs(const SpatialGrid& g, const std::vector<Vec3>& p,
                                              double r, const std::uint8_t* flag) {
  std::map<std::pair<int, int>, int> seen;
  g.for_each_point_partners(flag, [&](int i, const int* js, int m) {
    for (int k = 0; k < m; ++k) {
      const int j = js[k];
      EXPECT_NE(i, j);
      if ((p[i] - p[j]).squaredNorm() <= r * r) ++seen[{std::min(i, j), std::max(i, j)}];
    }
  });
  return seen;
}

void expect_every_pair_once(const std::vector<Vec3>& p, double r, const std::uint8_t* flag) {
  SpatialGrid g;
  g.build(p.data(), static_cast<int>(p.size()), r);
  const auto seen = grid_pairs(g, p, r, flag);
  int want = 0;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j) {
      if ((p[i] - p[j]).squaredNorm() > r * r) continue;
      if (flag && !flag[i] && !flag[j]) continue;  // may be left out
      ++want;
      const auto it = seen.find({static_cast<int>(i), static_cast<int>(j)});
      ASSERT_TRUE(it != seen.end()) << "pair " << i << "," << j << " missing";
      EXPECT_EQ(it->second, 1) << "pair " << i << "," << j;
    }
  if (!flag) {
    EXPECT_EQ(static_cast<int>(seen.size()), want);  // nothing beyond r
  }
  for (const auto& [pair, count] : seen) EXPECT_EQ(count, 1);
}

TEST(SpatialGrid, EveryPairWithinTheRadiusExactlyOnce) {
  expect_every_pair_once(random_points(400, 30, 1), 6.0, nullptr);
}

TEST(SpatialGrid, PairsAtExactlyTheRadiusAndCoincidentPointsAreIn) {
  // A lattice of spacing equal to the radius (every neighbour at exactly r,
  // cell boundaries through the points) and a point repeated.
  std::vector<Vec3> p;
  for (int x = 0; x < 5; ++x)
    for (int y = 0; y < 5; ++y)
      for (int z = 0; z < 3; ++z) p.emplace_back(10.0 * x, 10.0 * y, 10.0 * z + 5);
  p.push_back(p[7]);
  expect_every_pair_once(p, 10.0, nullptr);
}

TEST(SpatialGrid, SpreadPointsGrowTheCellsAndStillGiveEveryPair) {
  // 3 far clusters: a dense grid over the bounding box would need far more
  // cells than the 8 per point allowed, so the cells grow.
  std::vector<Vec3> p = random_points(60, 3, 2);
  for (int i = 0; i < 60; ++i) p.push_back(p[i] + Vec3(5000, 0, 0));
  for (int i = 0; i < 60; ++i) p.push_back(p[i] + Vec3(0, 0, 7000));
  SpatialGrid g;
  g.build(p.data(), static_cast<int>(p.size()), 2.0);
  EXPECT_GT(g.cell_m(), 2.0 * 10);  // grown well past the 2 m asked for
  expect_every_pair_once(p, 2.0, nullptr);
}

TEST(SpatialGrid, FlaggedPointsKeepAllTheirPairs) {
  const std::vector<Vec3> p = random_points(300, 25, 3);
  std::vector<std::uint8_t> flag(p.size(), 0);
  for (size_t i = 0; i < p.size(); i += 7) flag[i] = 1;
  expect_every_pair_once(p, 5.0, flag.data());
  // With no point flagged nothing needs visiting.
  std::vector<std::uint8_t> none(p.size(), 0);
  SpatialGrid g;
  g.build(p.data(), static_cast<int>(p.size()), 5.0);
  EXPECT_TRUE(grid_pairs(g, p, 5.0, none.data()).empty());
}

TEST(SpatialGrid, BallQueryMatchesBruteForce) {
  const std::vector<Vec3> p = random_points(500, 40, 4);
  SpatialGrid g;
  g.build(p.data(), static_cast<int>(p.size()), 8.0);
  Rng rng(5);
  for (int t = 0; t < 50; ++t) {
    // Query radii smaller and larger than a cell, centres inside and outside.
    const Vec3 q(rng.uniform(-60, 60), rng.uniform(-60, 60), rng.uniform(-20, 60));
    const double r = rng.uniform(1, 25);
    std::vector<int> got, want;
    g.for_each_within(q, r, [&](int j, double d2) {
      EXPECT_DOUBLE_EQ(d2, (p[j] - q).squaredNorm());
      got.push_back(j);
    });
    for (size_t j = 0; j < p.size(); ++j)
      if ((p[j] - q).squaredNorm() <= r * r) want.push_back(static_cast<int>(j));
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, want) << "query " << t;
  }
}

}  // namespace
}  // namespace skyherd
