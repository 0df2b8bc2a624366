// The sheep model's default pair kernel (pairs by rank over a structure of
// arrays, vector loops on the baseline and the AVX2 path) against the scalar
// kernel kept as the reference (pairs by index, add_partners): the same bits
// for every sheep, on random layouts with the awkward cases planted in them
// (pairs exactly at R_s, coincident centres, a navigator within 2 r_safe),
// on both neighbour paths (direct scan up to 48 sheep, grid above), for all
// sheep and for random subsets, with and without coasting sheep.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "agents/sheep_model.hpp"
#include "core/rng.hpp"

namespace skyherd {
namespace {

constexpr double kRs = 10.0;  // R_s: whole numbers, so d = R_s can be planted exactly
constexpr double kRSafe = 0.75;

SheepModelParams params() {
  SheepModelParams m;
  m.w_coh = 0.3;
  m.w_sep = 2.0;
  m.w_ali = 0.9;
  m.w_esc = 20.0;
  m.w_v = 0.05;
  m.delta_m = 0.5;
  m.tau_s = 0.06;
  return m;
}

MotionLimits limits() {
  MotionLimits l;
  l.v_max_hor_mps = 3;
  l.v_max_up_mps = 2;
  l.v_max_down_mps = 1.5;
  l.a_max_hor_mps2 = 2;
  l.a_max_up_mps2 = l.a_max_down_mps2 = 1.5;
  return l;
}

struct Layout {
  std::vector<Vec3> p, v;
  Vec3 nav = Vec3::Zero();
};

// n sheep in a ball about the model's spacing apart, then the planted cases:
// sheep 1 exactly R_s from sheep 0 along x (integer coordinates, so the
// squared distance is exactly R_s^2), sheep 3 on top of sheep 2, sheep 5
// exactly R_s from sheep 4 along a diagonal of whole numbers (6, 8, 0), and
// the navigator within 2 r_safe of sheep 6.
Layout random_layout(int n, std::uint64_t seed) {
  Rng rng(seed);
  Layout l;
  const double radius = 3.0 * std::cbrt(static_cast<double>(n));
  for (int i = 0; i < n; ++i) {
    l.p.push_back(Vec3(0, 0, 30) + rng.in_ball(radius));
    l.v.emplace_back(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-1, 1));
  }
  l.p[0] = Vec3(3, -4, 30);
  l.p[1] = Vec3(3 + kRs, -4, 30);
  l.p[3] = l.p[2];
  l.p[4] = Vec3(-5, 2, 27);
  l.p[5] = l.p[4] + Vec3(6, 8, 0);
  l.nav = l.p[6] + Vec3(0.4, -0.3, 0.6);  // 0.78 m < 2 r_safe = 1.5 m
  return l;
}

// The accelerations and nearest distances of the needed sheep.
struct Result {
  std::vector<Vec3> a;
  std::vector<double> nearest;
};

Result run(SheepModel& m, const Layout& l, int n_active, const std::uint8_t* need) {
  const int n = static_cast<int>(l.p.size());
  const SheepPopulation pop{l.p.data(), l.v.data(), n, &l.nav, n_active};
  Result r;
  r.a.assign(n, Vec3::Constant(-7.0));
  r.nearest.assign(n, -7.0);
  m.accelerations_of(pop, need, r.a.data(), r.nearest.data());
  return r;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_bits(const Result& got, const Result& want, const std::string& what) {
  ASSERT_EQ(got.a.size(), want.a.size());
  for (size_t i = 0; i < want.a.size(); ++i) {
    for (int c = 0; c < 3; ++c)
      ASSERT_TRUE(same_bits(got.a[i][c], want.a[i][c]))
          << what << ": sheep " << i << " a[" << c << "] " << got.a[i][c] << " vs " << want.a[i][c];
    ASSERT_TRUE(same_bits(got.nearest[i], want.nearest[i]))
        << what << ": sheep " << i << " nearest " << got.nearest[i] << " vs " << want.nearest[i];
  }
}

std::vector<VectorPath> paths() {
  std::vector<VectorPath> out = {VectorPath::Baseline};
  if (vector_path_available(VectorPath::Avx2)) out.push_back(VectorPath::Avx2);
  return out;
}

void check_layout(int n, int n_active, std::uint64_t seed) {
  const Layout l = random_layout(n, seed);
  SheepModel reference(params(), limits(), kRSafe, kRs);
  reference.set_reference_kernel(true);
  Rng rng(seed + 1000);
  // All sheep, then random subsets of every density.
  std::vector<std::vector<std::uint8_t>> needs = {{}};
  for (double frac : {0.05, 0.3, 0.8}) {
    std::vector<std::uint8_t> need(n_active);
    for (auto& f : need) f = rng.uniform() < frac;
    needs.push_back(need);
  }
  for (const auto& need : needs) {
    const std::uint8_t* np = need.empty() ? nullptr : need.data();
    const Result want = run(reference, l, n_active, np);
    for (VectorPath path : paths()) {
      SheepModel m(params(), limits(), kRSafe, kRs);
      m.set_vector_path(path);
      ASSERT_EQ(m.vector_path(), path);
      expect_same_bits(run(m, l, n_active, np), want,
                       std::string(vector_path_name(path)) + " n=" + std::to_string(n) +
                           (np ? " subset" : " all"));
    }
  }
}

TEST(PairKernel, DirectPathMatchesTheReferenceBitForBit) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) check_layout(14 + static_cast<int>(seed), 14 + static_cast<int>(seed), seed);
  check_layout(48, 48, 99);
}

TEST(PairKernel, GridPathMatchesTheReferenceBitForBit) {
  for (int n : {49, 120, 400}) check_layout(n, n, 7 + n);
}

TEST(PairKernel, CoastingSheepAreSeenNotSummed) {
  check_layout(30, 20, 3);
  check_layout(150, 90, 4);
}

TEST(PairKernel, PlantedCasesAreCounted) {
  // The planted pairs are what they claim, so the tests above cover them: a
  // pair at exactly R_s is seen (the observation is inclusive), coincident
  // sheep are at distance 0, and the navigator is within 2 r_safe.
  const Layout l = random_layout(30, 5);
  EXPECT_EQ((l.p[1] - l.p[0]).squaredNorm(), kRs * kRs);
  EXPECT_EQ((l.p[5] - l.p[4]).squaredNorm(), kRs * kRs);
  EXPECT_EQ((l.p[3] - l.p[2]).squaredNorm(), 0.0);
  EXPECT_LT((l.nav - l.p[6]).norm(), 2 * kRSafe);
  SheepModel m(params(), limits(), kRSafe, kRs);
  const Result r = run(m, l, 30, nullptr);
  EXPECT_EQ(r.nearest[2], 0.0);
  EXPECT_EQ(r.nearest[3], 0.0);
  for (int i = 0; i < 30; ++i) EXPECT_TRUE(std::isfinite(r.a[i].squaredNorm())) << i;
}

TEST(PairKernel, SquaredDistanceOrderIsEigens) {
  // The vector loops compute (dx dx + dy dy) + dz dz; the reference kernel
  // calls Eigen's squaredNorm. Both must round the same way.
  Rng rng(11);
  for (int k = 0; k < 100000; ++k) {
    const Vec3 a = rng.in_ball(50), b = rng.in_ball(50);
    const Vec3 d = a - b;
    const double mine = d.x() * d.x() + d.y() * d.y() + d.z() * d.z();
    ASSERT_TRUE(same_bits(mine, d.squaredNorm())) << k;
  }
}

}  // namespace
}  // namespace skyherd
