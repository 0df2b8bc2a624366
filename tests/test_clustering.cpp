// DBSCAN and the selection of the guidance target (paper section 4.1,
// docs/clustering.md): hand-made layouts whose labels and modes are worked
// out by hand in the comments, plus brute-force checks of DBSCAN's
// definitions on random points.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

#include "controllers/dbscan.hpp"
#include "controllers/target_selection.hpp"
#include "core/rng.hpp"

namespace skyherd {
namespace {

using Labels = std::vector<int>;

std::vector<Vec3> on_x(const std::vector<double>& x) {
  std::vector<Vec3> p;
  for (double v : x) p.emplace_back(v, 0, 0);
  return p;
}

void expect_vec(const Vec3& got, const Vec3& want) {
  EXPECT_NEAR(got.x(), want.x(), 1e-12);
  EXPECT_NEAR(got.y(), want.y(), 1e-12);
  EXPECT_NEAR(got.z(), want.z(), 1e-12);
}

// ---------------------------------------------------------------- DBSCAN

TEST(Dbscan, ChainSpacedJustUnderEpsIsOneCluster) {
  // Neighbours 0.99 apart with eps 1: each reaches the next, so the chain is
  // one cluster although its ends are 3.96 apart.
  EXPECT_EQ(dbscan(on_x({0, 0.99, 1.98, 2.97, 3.96}), 1.0, 1), (Labels{0, 0, 0, 0, 0}));
}

TEST(Dbscan, ChainSpacedJustOverEpsSplits) {
  EXPECT_EQ(dbscan(on_x({0, 1.01, 2.02, 3.03, 4.04}), 1.0, 1), (Labels{0, 1, 2, 3, 4}));
  // One gap over eps in a chain otherwise under it: two clusters, split there.
  EXPECT_EQ(dbscan(on_x({0, 0.99, 1.98, 2.99, 3.98}), 1.0, 1), (Labels{0, 0, 0, 1, 1}));
}

TEST(Dbscan, DistanceEqualToEpsIsANeighbour) {
  // 0.5 and 0.25 are exact in binary: |p - q| = eps exactly, and <= holds.
  EXPECT_EQ(dbscan(on_x({0, 0.5}), 0.5, 1), (Labels{0, 0}));
  EXPECT_EQ(dbscan(on_x({0, 0.5}), 0.4375, 1), (Labels{0, 1}));
}

TEST(Dbscan, IsolatedPointsAreClustersWithMinPts1AndNoiseWithMinPts3) {
  const std::vector<Vec3> p = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}};
  EXPECT_EQ(dbscan(p, 1.0, 1), (Labels{0, 1, 2}));
  EXPECT_EQ(dbscan(p, 1.0, 3), (Labels{-1, -1, -1}));
  EXPECT_EQ(dbscan(p, 1.0, 2), (Labels{-1, -1, -1}));
}

TEST(Dbscan, MinPtsCountsThePointItself) {
  // Three points within eps of each other: each neighbourhood holds 3 (itself
  // included), so all are core with min_pts 3 and none with min_pts 4.
  const std::vector<Vec3> three = on_x({0, 0.5, 1.0});
  EXPECT_EQ(dbscan(three, 1.0, 3), (Labels{0, 0, 0}));
  EXPECT_EQ(dbscan(three, 1.0, 4), (Labels{-1, -1, -1}));
  // Two points: neighbourhoods of 2.
  EXPECT_EQ(dbscan(on_x({0, 0.5}), 1.0, 2), (Labels{0, 0}));
  EXPECT_EQ(dbscan(on_x({0, 0.5}), 1.0, 3), (Labels{-1, -1}));
}

// Two clusters A and B of four cores each, with one border point b between
// them, within eps of one core of each; and a noise point. eps 1, min_pts 4:
//   A: 0, 0.3, 0.6, 0.9 (each sees the 4 of A)     b: 1.8 (sees 0.9, 2.7, itself: 3)
//   B: 2.7, 3.0, 3.3, 3.6 (each sees the 4 of B)   noise: 10
// b is not core, so A and B stay apart; b can join either.
const std::vector<double> kA = {0, 0.3, 0.6, 0.9};
const std::vector<double> kB = {2.7, 3.0, 3.3, 3.6};
constexpr double kBorder = 1.8, kNoisePt = 10;

std::vector<double> concat(std::initializer_list<std::vector<double>> parts) {
  std::vector<double> out;
  for (const auto& v : parts) out.insert(out.end(), v.begin(), v.end());
  return out;
}

TEST(Dbscan, BorderPointJoinsTheLowestLabelReachingIt) {
  // A first: A is cluster 0, B cluster 1, b goes to 0 (A).
  EXPECT_EQ(dbscan(on_x(concat({kA, kB, {kBorder, kNoisePt}})), 1.0, 4),
            (Labels{0, 0, 0, 0, 1, 1, 1, 1, 0, -1}));
  // B first: B is cluster 0, A cluster 1, b goes to 0, now B. The distances
  // are the same both ways (0.9): only the label decides.
  EXPECT_EQ(dbscan(on_x(concat({kB, kA, {kBorder, kNoisePt}})), 1.0, 4),
            (Labels{0, 0, 0, 0, 1, 1, 1, 1, 0, -1}));
}

TEST(Dbscan, BorderPointFirstJoinsItsLowestIndexCoreNeighbour) {
  // b at index 0 is the lowest member of whichever cluster it joins, so that
  // cluster is 0; it joins the cluster of its lowest-index core neighbour:
  // B's 2.7 at index 1 (A's 0.9 is at index 8).
  EXPECT_EQ(dbscan(on_x(concat({{kBorder}, kB, kA})), 1.0, 4),
            (Labels{0, 0, 0, 0, 0, 1, 1, 1, 1}));
  // A's 0.9 at index 4, B's 2.7 at index 5: A.
  EXPECT_EQ(dbscan(on_x(concat({{kBorder}, kA, kB})), 1.0, 4),
            (Labels{0, 0, 0, 0, 0, 1, 1, 1, 1}));
}

TEST(Dbscan, LabelsNumberedByLowestMemberIndex) {
  // Three groups far apart, interleaved in the input: {0, 2} near x = 100,
  // {1, 4} near 0, {3} at 50. First appearances: index 0, 1, 3.
  const std::vector<Vec3> p = on_x({100, 0, 100.5, 50, 0.5});
  const Labels want = {0, 1, 0, 2, 1};
  EXPECT_EQ(dbscan(p, 1.0, 1), want);
  EXPECT_EQ(dbscan(p, 1.0, 1), want);  // same input, same labels
}

TEST(Dbscan, ZeroEpsGroupsCoincidentPointsOnly) {
  const std::vector<Vec3> p = {{1, 1, 1}, {1, 1, 1}, {2, 1, 1}};
  EXPECT_EQ(dbscan(p, 0.0, 1), (Labels{0, 0, 1}));
  EXPECT_EQ(dbscan(p, 0.0, 2), (Labels{0, 0, -1}));
}

TEST(Dbscan, PointsFarApartStillClusterLocally) {
  // A spread of 1e6 m makes the grid coarsen its cells; the result must not.
  EXPECT_EQ(dbscan(on_x({0, 0.5, 1e6, 1e6 + 0.5}), 1.0, 1), (Labels{0, 0, 1, 1}));
}

TEST(Dbscan, EmptyInputAndBadArguments) {
  EXPECT_TRUE(dbscan({}, 1.0, 1).empty());
  EXPECT_THROW(dbscan(on_x({0}), 1.0, 0), std::invalid_argument);
  EXPECT_THROW(dbscan(on_x({0}), -1.0, 1), std::invalid_argument);
  EXPECT_THROW(dbscan(on_x({0}), std::nan(""), 1), std::invalid_argument);
}

// Union-find for the brute-force references.
struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

std::vector<Vec3> random_points(std::uint64_t seed, int n, double side_m) {
  Rng rng(seed);
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i)
    p.emplace_back(rng.uniform(0, side_m), rng.uniform(0, side_m), rng.uniform(0, side_m));
  return p;
}

bool within(const Vec3& a, const Vec3& b, double eps) {
  return (a - b).squaredNorm() <= eps * eps;
}

TEST(Dbscan, MinPts1IsSingleLinkageOnRandomPoints) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    for (double eps : {1.0, 1.5, 2.5}) {
      const std::vector<Vec3> p = random_points(seed, 400, 20.0);
      const int n = static_cast<int>(p.size());
      UnionFind uf(n);
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          if (within(p[i], p[j], eps)) uf.unite(i, j);
      // Canonical labels of the reference: by first appearance of each root.
      std::map<int, int> label_of_root;
      Labels want(n);
      for (int i = 0; i < n; ++i) {
        const int r = uf.find(i);
        if (!label_of_root.count(r)) label_of_root[r] = static_cast<int>(label_of_root.size());
        want[i] = label_of_root[r];
      }
      // The layouts must be neither all singletons nor one blob to test much.
      ASSERT_GT(label_of_root.size(), 1u);
      ASSERT_LT(label_of_root.size(), static_cast<size_t>(n) - 20);
      EXPECT_EQ(dbscan(p, eps, 1), want) << "seed " << seed << " eps " << eps;
    }
  }
}

TEST(Dbscan, DefinitionsHoldOnRandomPointsWithMinPts4) {
  const double eps = 2.0;
  const int min_pts = 4;
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    const std::vector<Vec3> p = random_points(seed, 300, 20.0);
    const int n = static_cast<int>(p.size());
    // Core points and their components, straight from the definitions.
    std::vector<bool> core(n);
    for (int i = 0; i < n; ++i) {
      int count = 0;
      for (int j = 0; j < n; ++j) count += within(p[i], p[j], eps);
      core[i] = count >= min_pts;
    }
    UnionFind uf(n);
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (core[i] && core[j] && within(p[i], p[j], eps)) uf.unite(i, j);

    const Labels got = dbscan(p, eps, min_pts);
    int n_core = 0, n_border = 0, n_noise = 0;
    for (int i = 0; i < n; ++i) {
      if (core[i]) {
        ++n_core;
        ASSERT_GE(got[i], 0);
        for (int j = 0; j < n; ++j) {
          if (!core[j]) continue;
          EXPECT_EQ(got[i] == got[j], uf.find(i) == uf.find(j)) << i << " " << j;
        }
        continue;
      }
      // Non-core: the lowest label among its core neighbours, or noise.
      int lowest = -1;
      for (int j = 0; j < n; ++j)
        if (core[j] && within(p[i], p[j], eps) && (lowest < 0 || got[j] < lowest))
          lowest = got[j];
      lowest < 0 ? ++n_noise : ++n_border;
      EXPECT_EQ(got[i], lowest) << "point " << i;
    }
    // Labels appear in increasing order of first member: 0, 1, 2, ...
    int next = 0;
    for (int i = 0; i < n; ++i) {
      if (got[i] == next) {
        ++next;
      } else {
        EXPECT_LT(got[i], next) << "point " << i;
      }
    }
    // Every kind of point must occur for the check to mean something.
    EXPECT_GT(n_core, 0);
    EXPECT_GT(n_border, 0);
    EXPECT_GT(n_noise, 0);
    EXPECT_GT(next, 1);
  }
}

// ---------------------------------------------------------- target selection

// Observed sheep, added in increasing id order.
struct Obs {
  std::vector<int> ids;
  std::vector<Vec3> p;
  void add(int id, const Vec3& x) {
    ids.push_back(id);
    p.push_back(x);
  }
  // 5 sheep: the centre and 1 m either side along x and y; centroid c.
  void blob(int first_id, const Vec3& c) {
    const Vec3 d[5] = {{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
    for (int k = 0; k < 5; ++k) add(first_id + k, c + d[k]);
  }
  // 2 sheep 1 m apart along x; centroid c.
  void pair(int first_id, const Vec3& c) {
    add(first_id, c - Vec3(0.5, 0, 0));
    add(first_id + 1, c + Vec3(0.5, 0, 0));
  }
};

std::vector<int> range(int first, int last) {  // first..last inclusive
  std::vector<int> v;
  for (int i = first; i <= last; ++i) v.push_back(i);
  return v;
}

// eps 2 joins the 1 m spacings of blobs and pairs; collect beyond 5 m.
TargetSelectionParams params(IgnoreShape shape = IgnoreShape::None) {
  TargetSelectionParams prm;
  prm.eps_m = 2.0;
  prm.min_pts = 1;
  prm.separation_threshold_m = 5.0;
  prm.ignore.shape = shape;
  prm.ignore.radius_m = 5.0;
  prm.ignore.half_angle_deg = 10.0;
  return prm;
}

const Vec3 kOrigin(0, 0, 10);
const Vec3 kSideGoal(0, -100, 10);  // off to the side of layouts along +x

TEST(TargetSelection, SingleClusterIsGuidanceToTheGoal) {
  Obs o;
  o.blob(10, kOrigin);
  const TargetSelection s = select_target(params(), o.ids, o.p, kSideGoal);
  EXPECT_EQ(s.mode, TargetMode::Guidance);
  EXPECT_EQ(s.n_clusters, 1);
  EXPECT_EQ(s.cluster_sizes, (std::vector<int>{5}));
  EXPECT_EQ(s.main_label, 0);
  EXPECT_EQ(s.target_label, 0);
  EXPECT_EQ(s.main_ids, range(10, 14));
  EXPECT_EQ(s.target_ids, range(10, 14));
  EXPECT_TRUE(s.main_observed);
  expect_vec(s.main_centroid_m, kOrigin);
  expect_vec(s.target_centroid_m, kOrigin);
  expect_vec(s.target_goal_m, kSideGoal);
}

TEST(TargetSelection, TwoFarClustersCollectTheSmallerIntoTheLarger) {
  // Blob at the origin (5), pair at x = 30 (2): nearest members 1 and 29.5,
  // 28.5 m apart > 5.
  Obs o;
  o.blob(0, kOrigin);
  o.pair(5, {30, 0, 10});
  const TargetSelection s = select_target(params(), o.ids, o.p, kSideGoal);
  EXPECT_EQ(s.mode, TargetMode::Collection);
  EXPECT_EQ(s.cluster_sizes, (std::vector<int>{5, 2}));
  EXPECT_EQ(s.main_label, 0);
  EXPECT_EQ(s.target_label, 1);
  EXPECT_EQ(s.main_ids, range(0, 4));
  EXPECT_EQ(s.target_ids, range(5, 6));
  expect_vec(s.target_centroid_m, {30, 0, 10});
  expect_vec(s.target_goal_m, kOrigin);  // bring the target to the main cluster
}

TEST(TargetSelection, MainIsTheLargestNotTheLowestLabel) {
  // The pair has the lower ids, so it is cluster 0; the blob (cluster 1) is
  // larger and is the main cluster.
  Obs o;
  o.pair(0, {30, 0, 10});
  o.blob(2, kOrigin);
  const TargetSelection s = select_target(params(), o.ids, o.p, kSideGoal);
  EXPECT_EQ(s.mode, TargetMode::Collection);
  EXPECT_EQ(s.main_label, 1);
  EXPECT_EQ(s.target_label, 0);
  EXPECT_EQ(s.main_ids, range(2, 6));
  EXPECT_EQ(s.target_ids, range(0, 1));
}

TEST(TargetSelection, EqualSizesMainIsTheLowestLabel) {
  Obs o;
  o.blob(0, {50, 0, 10});
  o.blob(5, kOrigin);
  const TargetSelection s = select_target(params(), o.ids, o.p, kSideGoal);
  EXPECT_EQ(s.main_label, 0);
  expect_vec(s.main_centroid_m, {50, 0, 10});
  EXPECT_EQ(s.target_label, 1);
}

TEST(TargetSelection, TargetIsTheFarthestCluster) {
  // Pairs at 20 m (x) and 40 m (y) from the main centroid: the 40 m one.
  Obs o;
  o.blob(0, kOrigin);
  o.pair(5, {20, 0, 10});
  o.pair(7, {0, 40, 10});
  const TargetSelection s = select_target(params(), o.ids, o.p, kSideGoal);
  EXPECT_EQ(s.mode, TargetMode::Collection);
  EXPECT_EQ(s.target_label, 2);
  EXPECT_EQ(s.target_ids, range(7, 8));
}

TEST(TargetSelection, EquallyFarClustersTargetIsTheLowestLabel) {
  Obs o;
  o.blob(0, kOrigin);
  o.pair(5, {0, 30, 10});
  o.pair(7, {30, 0, 10});
  const TargetSelection s = select_target(params(), o.ids, o.p, {0, -100, 10});
  EXPECT_EQ(s.target_label, 1);
  EXPECT_EQ(s.target_ids, range(5, 6));
}

TEST(TargetSelection, ClustersWithinTheSeparationThresholdAreGuidance) {
  // Pair at 4.5: members 4 and 5, nearest blob member at 1: separation 3,
  // over eps (two clusters) but not over the threshold 5.
  Obs o;
  o.blob(0, kOrigin);
  o.pair(5, {4.5, 0, 10});
  const TargetSelection s = select_target(params(), o.ids, o.p, kSideGoal);
  EXPECT_EQ(s.n_clusters, 2);
  EXPECT_EQ(s.mode, TargetMode::Guidance);
  EXPECT_EQ(s.target_label, s.main_label);
  EXPECT_EQ(s.target_ids, range(0, 4));
}

TEST(TargetSelection, SeparationEqualToTheThresholdDoesNotCollect) {
  // Pair at 6.5: members 6 and 7, separation exactly 5 (exact in binary).
  Obs at;
  at.blob(0, kOrigin);
  at.pair(5, {6.5, 0, 10});
  EXPECT_EQ(select_target(params(), at.ids, at.p, kSideGoal).mode, TargetMode::Guidance);
  // Pair at 6.75: separation 5.25 > 5.
  Obs over;
  over.blob(0, kOrigin);
  over.pair(5, {6.75, 0, 10});
  EXPECT_EQ(select_target(params(), over.ids, over.p, kSideGoal).mode, TargetMode::Collection);
}

// Goal at x = 100 straight ahead of a main cluster at the origin; a pair at c.
TargetMode mode_with_pair_at(const Vec3& c, IgnoreShape shape) {
  Obs o;
  o.blob(0, kOrigin);
  o.pair(5, c);
  return select_target(params(shape), o.ids, o.p, {100, 0, 10}).mode;
}

TEST(TargetSelection, ClusterOnTheWayToTheGoalIsIgnored) {
  const auto cyl = IgnoreShape::Cylinder;
  // Halfway, 3 m off the axis (cylinder radius 5): swept up on the way.
  EXPECT_EQ(mode_with_pair_at({50, 3, 10}, cyl), TargetMode::Guidance);
  EXPECT_EQ(mode_with_pair_at({50, 0, 13}, cyl), TargetMode::Guidance);  // 3 m above
  // The same cluster off to the side (20 m off the axis): collected.
  EXPECT_EQ(mode_with_pair_at({50, 20, 10}, cyl), TargetMode::Collection);
  // Without an ignore region, even the one on the way is collected.
  EXPECT_EQ(mode_with_pair_at({50, 3, 10}, IgnoreShape::None), TargetMode::Collection);
}

TEST(TargetSelection, IgnoreRegionIsOnlyBetweenTheMainClusterAndTheGoal) {
  const auto cyl = IgnoreShape::Cylinder;
  EXPECT_EQ(mode_with_pair_at({-50, 0, 10}, cyl), TargetMode::Collection);  // behind
  EXPECT_EQ(mode_with_pair_at({150, 0, 10}, cyl), TargetMode::Collection);  // past the goal
  EXPECT_EQ(mode_with_pair_at({100, 0, 10}, cyl), TargetMode::Guidance);    // at it: t = 1
}

TEST(TargetSelection, ConeWidensTowardsTheGoal) {
  // (90, 12): 12 m off the axis, over the cylinder's 5, but at atan(12/90) =
  // 7.6 deg inside the cone's 10.
  EXPECT_EQ(mode_with_pair_at({90, 12, 10}, IgnoreShape::Cylinder), TargetMode::Collection);
  EXPECT_EQ(mode_with_pair_at({90, 12, 10}, IgnoreShape::Cone), TargetMode::Guidance);
  // (20, 4.5): inside the cylinder, but at atan(4.5/20) = 12.7 deg outside the cone.
  EXPECT_EQ(mode_with_pair_at({20, 4.5, 10}, IgnoreShape::Cylinder), TargetMode::Guidance);
  EXPECT_EQ(mode_with_pair_at({20, 4.5, 10}, IgnoreShape::Cone), TargetMode::Collection);
}

TEST(TargetSelection, IgnoredClusterIsNotTheTargetEvenWhenFarthest) {
  // On the way at 90 m (ignored) and off to the side at 30 m: collect the
  // side one.
  Obs o;
  o.blob(0, kOrigin);
  o.pair(5, {90, 0, 10});
  o.pair(7, {0, 30, 10});
  const TargetSelection s =
      select_target(params(IgnoreShape::Cylinder), o.ids, o.p, {100, 0, 10});
  EXPECT_EQ(s.mode, TargetMode::Collection);
  EXPECT_EQ(s.target_ids, range(7, 8));
}

TEST(TargetSelection, NoIgnoreRegionWhenTheMainClusterIsAtTheGoal) {
  TargetSelectionParams prm = params(IgnoreShape::Cylinder);
  prm.ignore.radius_m = 1000;
  Obs o;
  o.blob(0, kOrigin);
  o.pair(5, {30, 0, 10});
  EXPECT_EQ(select_target(prm, o.ids, o.p, kOrigin).mode, TargetMode::Collection);
}

TEST(TargetSelection, InIgnoreRegionGeometry) {
  IgnoreRegion cyl{IgnoreShape::Cylinder, 2.0, 0.0};
  const Vec3 m(0, 0, 0), g(10, 0, 0);
  EXPECT_TRUE(in_ignore_region(cyl, m, g, {5, 2, 0}));      // on the surface
  EXPECT_FALSE(in_ignore_region(cyl, m, g, {5, 2.5, 0}));
  EXPECT_FALSE(in_ignore_region(cyl, m, g, {0, 0, 0}));     // t = 0: not ahead
  EXPECT_TRUE(in_ignore_region(cyl, m, g, {10, 0, 0}));     // t = 1
  EXPECT_FALSE(in_ignore_region(cyl, m, g, {10.5, 0, 0}));  // t > 1
  IgnoreRegion cone{IgnoreShape::Cone, 0.0, 45.0};         // lateral <= along
  EXPECT_TRUE(in_ignore_region(cone, m, g, {8, 7.9, 0}));
  EXPECT_FALSE(in_ignore_region(cone, m, g, {8, 8.1, 0}));
  EXPECT_FALSE(in_ignore_region(IgnoreRegion{}, m, g, {5, 0, 0}));  // None
}

TEST(TargetSelection, NoiseIsNeverCollected) {
  // A lone straggler 40 m away: its own cluster with min_pts 1 (collected),
  // noise with min_pts 2 (left alone).
  Obs o;
  o.blob(0, kOrigin);
  o.add(5, {40, 0, 10});
  const TargetSelection one = select_target(params(), o.ids, o.p, kSideGoal);
  EXPECT_EQ(one.mode, TargetMode::Collection);
  EXPECT_EQ(one.target_ids, (std::vector<int>{5}));
  TargetSelectionParams prm = params();
  prm.min_pts = 2;
  const TargetSelection two = select_target(prm, o.ids, o.p, kSideGoal);
  EXPECT_EQ(two.mode, TargetMode::Guidance);
  EXPECT_EQ(two.n_clusters, 1);
  EXPECT_EQ(two.labels, (Labels{0, 0, 0, 0, 0, -1}));
}

TEST(TargetSelection, NothingObservedIsModeNone) {
  const TargetSelection s = select_target(params(), {}, {}, kSideGoal);
  EXPECT_EQ(s.mode, TargetMode::None);
  EXPECT_EQ(s.n_clusters, 0);
  EXPECT_FALSE(s.main_observed);
  EXPECT_EQ(s.main_label, -1);
}

TEST(TargetSelection, BadInputThrows) {
  EXPECT_THROW(select_target(params(), {1, 0}, on_x({0, 1}), kSideGoal), std::invalid_argument);
  EXPECT_THROW(select_target(params(), {0, 0}, on_x({0, 1}), kSideGoal), std::invalid_argument);
  EXPECT_THROW(select_target(params(), {0}, on_x({0, 1}), kSideGoal), std::invalid_argument);
  TargetSelectionParams prm = params();
  prm.min_pts = 0;
  EXPECT_THROW(TargetSelector{prm}, std::invalid_argument);
  prm = params();
  prm.ignore.half_angle_deg = 90;
  EXPECT_THROW(TargetSelector{prm}, std::invalid_argument);
  prm = params();
  prm.separation_threshold_m = -1;
  EXPECT_THROW(TargetSelector{prm}, std::invalid_argument);
}

// ------------------------------------------------- anti-chattering memory

// Cycle 1 of the memory tests: main blob ids 0..4 at the origin, target pair
// ids 5, 6 at x = 40.
TargetSelector started_collection() {
  TargetSelector sel(params());
  Obs o;
  o.blob(0, kOrigin);
  o.pair(5, {40, 0, 10});
  const TargetSelection s = sel.update(o.ids, o.p, kSideGoal);
  EXPECT_EQ(s.mode, TargetMode::Collection);
  EXPECT_TRUE(s.collection_started);
  EXPECT_TRUE(sel.memory().active);
  EXPECT_EQ(sel.memory().main_ids, range(0, 4));
  EXPECT_EQ(sel.memory().target_ids, range(5, 6));
  return sel;
}

TEST(TargetSelector, MainAndTargetFollowTheRecordedMembers) {
  TargetSelector sel = started_collection();
  // Cycle 2: eight newly seen sheep (ids 7..14, x = 31.5..38.5, 1 m apart)
  // join the target pair (now at 29.5, 30.5): a cluster of 10, larger than
  // the recorded main's 5. Labels: blob 0 (index 0), the 10 label 1.
  Obs o;
  o.blob(0, kOrigin);
  o.pair(5, {30, 0, 10});
  for (int k = 0; k < 8; ++k) o.add(7 + k, {31.5 + k, 0, 10});
  // Without memory the 10 would be the main cluster.
  EXPECT_EQ(select_target(params(), o.ids, o.p, kSideGoal).main_label, 1);
  const TargetSelection s = sel.update(o.ids, o.p, kSideGoal);
  EXPECT_EQ(s.mode, TargetMode::Collection);
  EXPECT_EQ(s.ended, CollectionEnd::None);
  EXPECT_FALSE(s.collection_started);
  EXPECT_EQ(s.cluster_sizes, (std::vector<int>{5, 10}));
  EXPECT_EQ(s.main_label, 0);
  EXPECT_EQ(s.target_label, 1);
  EXPECT_EQ(s.main_ids, range(0, 4));
  EXPECT_EQ(s.target_ids, range(5, 14));
  expect_vec(s.target_goal_m, kOrigin);
  // The record is not refreshed during the collection.
  EXPECT_EQ(sel.memory().target_ids, range(5, 6));

  // Cycle 3: the recorded main splits, 3 (ids 0..2, centroid at the origin)
  // and 2 (ids 3, 4 at y = 20); the main cluster is the one with 3.
  Obs split;
  split.add(0, kOrigin);
  split.add(1, kOrigin + Vec3(1, 0, 0));
  split.add(2, kOrigin + Vec3(-1, 0, 0));
  split.add(3, {0, 20, 10});
  split.add(4, {1, 20, 10});
  split.pair(5, {30, 0, 10});
  const TargetSelection t = sel.update(split.ids, split.p, kSideGoal);
  EXPECT_EQ(t.mode, TargetMode::Collection);
  EXPECT_EQ(t.main_ids, range(0, 2));
  EXPECT_EQ(t.target_ids, range(5, 6));
  expect_vec(t.target_goal_m, kOrigin);
}

TEST(TargetSelector, MainIsTheClusterHoldingMostRecordedMembers) {
  TargetSelector sel = started_collection();
  // Recorded main ids 0..4 split: 0, 2, 4 together at the origin (3 sheep);
  // 1, 3 with unrecorded 7, 8, 9 at y = 20 (5 sheep, the larger). Labels by
  // first index: {0, 2, 4} 0, {1, 3, 7, 8, 9} 1, target pair {5, 6} 2. The
  // main cluster holds most recorded members: 3 against 2.
  Obs o;
  o.add(0, kOrigin);
  o.add(1, {0, 20, 10});
  o.add(2, kOrigin + Vec3(1, 0, 0));
  o.add(3, {1, 20, 10});
  o.add(4, kOrigin + Vec3(-1, 0, 0));
  o.pair(5, {30, 0, 10});
  for (int k = 0; k < 3; ++k) o.add(7 + k, {2.0 + k, 20, 10});
  EXPECT_EQ(select_target(params(), o.ids, o.p, kSideGoal).main_label, 1);  // largest
  const TargetSelection s = sel.update(o.ids, o.p, kSideGoal);
  EXPECT_EQ(s.mode, TargetMode::Collection);
  EXPECT_EQ(s.main_label, 0);
  EXPECT_EQ(s.main_ids, (std::vector<int>{0, 2, 4}));
  expect_vec(s.main_centroid_m, kOrigin);
  EXPECT_EQ(s.target_label, 2);
}

TEST(TargetSelector, RecordedTargetSplitEvenlyFollowsTheLowestLabel) {
  TargetSelector sel = started_collection();
  // Ids 5 and 6 apart, one each in clusters 1 and 2: a tie, label 1.
  Obs o;
  o.blob(0, kOrigin);
  o.add(5, {30, 0, 10});
  o.add(6, {0, 30, 10});
  const TargetSelection s = sel.update(o.ids, o.p, kSideGoal);
  EXPECT_EQ(s.mode, TargetMode::Collection);
  EXPECT_EQ(s.target_label, 1);
  EXPECT_EQ(s.target_ids, (std::vector<int>{5}));
}

TEST(TargetSelector, CollectionContinuesInsideTheSeparationThreshold) {
  TargetSelector sel = started_collection();
  // Pair at 4.5: separation 3 <= 5, which would not start a collection, but
  // it is not merged (3 > eps), so this one goes on.
  Obs o;
  o.blob(0, kOrigin);
  o.pair(5, {4.5, 0, 10});
  EXPECT_EQ(select_target(params(), o.ids, o.p, kSideGoal).mode, TargetMode::Guidance);
  const TargetSelection s = sel.update(o.ids, o.p, kSideGoal);
  EXPECT_EQ(s.mode, TargetMode::Collection);
  EXPECT_EQ(s.ended, CollectionEnd::None);
}

TEST(TargetSelector, CollectionEndsWhenTheTargetMerges) {
  TargetSelector sel = started_collection();
  // Pair at 2.5: its member at 2 is 1 m from the blob's at 1: one cluster.
  Obs o;
  o.blob(0, kOrigin);
  o.pair(5, {2.5, 0, 10});
  const TargetSelection s = sel.update(o.ids, o.p, kSideGoal);
  EXPECT_EQ(s.ended, CollectionEnd::Merged);
  EXPECT_EQ(s.mode, TargetMode::Guidance);  // selected afresh: one cluster
  EXPECT_EQ(s.main_ids, range(0, 6));
  expect_vec(s.target_goal_m, kSideGoal);
  EXPECT_FALSE(sel.memory().active);
}

TEST(TargetSelector, AfterAMergeTheNextCollectionStartsInTheSameCycle) {
  TargetSelector sel(params());
  // Cycle 1: pairs at 40 m (x) and 25 m (y): collect the one at 40.
  Obs o;
  o.blob(0, kOrigin);
  o.pair(5, {40, 0, 10});
  o.pair(7, {0, 25, 10});
  EXPECT_EQ(sel.update(o.ids, o.p, kSideGoal).target_ids, range(5, 6));
  // Cycle 2: ids 5, 6 merged; the pair at y = 25 is 24 m from the blob.
  Obs m;
  m.blob(0, kOrigin);
  m.pair(5, {2.5, 0, 10});
  m.pair(7, {0, 25, 10});
  const TargetSelection s = sel.update(m.ids, m.p, kSideGoal);
  EXPECT_EQ(s.ended, CollectionEnd::Merged);
  EXPECT_EQ(s.mode, TargetMode::Collection);
  EXPECT_TRUE(s.collection_started);
  EXPECT_EQ(s.main_ids, range(0, 6));
  EXPECT_EQ(s.target_ids, range(7, 8));
  EXPECT_EQ(sel.memory().main_ids, range(0, 6));
  EXPECT_EQ(sel.memory().target_ids, range(7, 8));
}

TEST(TargetSelector, CollectionEndsWhenTheTargetIsLost) {
  TargetSelector sel = started_collection();
  Obs o;
  o.blob(0, kOrigin);  // ids 5, 6 not observed
  const TargetSelection s = sel.update(o.ids, o.p, kSideGoal);
  EXPECT_EQ(s.ended, CollectionEnd::Lost);
  EXPECT_EQ(s.mode, TargetMode::Guidance);
  EXPECT_FALSE(sel.memory().active);
  // Nothing observed at all during a collection: lost, then nothing to do.
  TargetSelector sel2 = started_collection();
  const TargetSelection e = sel2.update({}, {}, kSideGoal);
  EXPECT_EQ(e.ended, CollectionEnd::Lost);
  EXPECT_EQ(e.mode, TargetMode::None);
}

TEST(TargetSelector, TargetSeenOnlyAsNoiseIsLost) {
  TargetSelectionParams prm = params();
  prm.min_pts = 2;  // the pair's members see each other: 2, core
  TargetSelector sel(prm);
  Obs o;
  o.blob(0, kOrigin);
  o.pair(5, {40, 0, 10});
  ASSERT_EQ(sel.update(o.ids, o.p, kSideGoal).mode, TargetMode::Collection);
  // The pair's members 20 m apart: each alone, noise.
  Obs n;
  n.blob(0, kOrigin);
  n.add(5, {40, 0, 10});
  n.add(6, {60, 0, 10});
  const TargetSelection s = sel.update(n.ids, n.p, kSideGoal);
  EXPECT_EQ(s.ended, CollectionEnd::Lost);
  EXPECT_EQ(s.mode, TargetMode::Guidance);
  EXPECT_EQ(s.labels, (Labels{0, 0, 0, 0, 0, -1, -1}));
}

TEST(TargetSelector, UnobservedMainUsesItsLastKnownCentroid) {
  TargetSelector sel = started_collection();  // main centroid at the origin
  // Cycle 2: only the target pair, now at x = 35.
  Obs t2;
  t2.pair(5, {35, 0, 10});
  const TargetSelection s2 = sel.update(t2.ids, t2.p, kSideGoal);
  EXPECT_EQ(s2.mode, TargetMode::Collection);
  EXPECT_FALSE(s2.main_observed);
  EXPECT_EQ(s2.main_label, -1);
  EXPECT_TRUE(s2.main_ids.empty());
  EXPECT_EQ(s2.target_label, 0);
  EXPECT_EQ(s2.target_ids, range(5, 6));
  expect_vec(s2.main_centroid_m, kOrigin);
  expect_vec(s2.target_goal_m, kOrigin);
  expect_vec(s2.target_centroid_m, {35, 0, 10});
  // Cycle 3: the main cluster seen again, moved to y = -4.
  Obs t3;
  t3.blob(0, {0, -4, 10});
  t3.pair(5, {30, 0, 10});
  const TargetSelection s3 = sel.update(t3.ids, t3.p, kSideGoal);
  EXPECT_TRUE(s3.main_observed);
  expect_vec(s3.main_centroid_m, {0, -4, 10});
  // Cycle 4: out of view again: the position from cycle 3, not cycle 1.
  Obs t4;
  t4.pair(5, {25, 0, 10});
  const TargetSelection s4 = sel.update(t4.ids, t4.p, kSideGoal);
  EXPECT_EQ(s4.mode, TargetMode::Collection);
  EXPECT_FALSE(s4.main_observed);
  expect_vec(s4.target_goal_m, {0, -4, 10});
}

TEST(TargetSelection, ModeNames) {
  EXPECT_STREQ(target_mode_name(TargetMode::Guidance), "guidance");
  EXPECT_STREQ(target_mode_name(TargetMode::Collection), "collection");
  EXPECT_STREQ(target_mode_name(TargetMode::None), "none");
  EXPECT_STREQ(collection_end_name(CollectionEnd::Merged), "merged");
  EXPECT_STREQ(collection_end_name(CollectionEnd::Lost), "lost");
}

}  // namespace
}  // namespace skyherd
