// world/sensing.hpp: a perfect sensor sees eq. (obs)'s set and the true
// states bit for bit; the delay returns the state of d steps ago; the range
// is judged on true positions; the noise has the given standard deviation
// per component and the dropout its probability (tolerances from the sample
// size); draws depend only on their keys.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/rng.hpp"
#include "world/sensing.hpp"

namespace skyherd {
namespace {

// n agents moving on straight lines: agent i at step k.
Vec3 pos(int i, std::int64_t k) { return Vec3(3.0 * i + 0.5 * k, 2.0 * (i % 5) - 0.1 * k, 10 + i % 3); }
Vec3 vel(int i, std::int64_t k) { return Vec3(0.5 + 0.01 * i, -0.1 + 0.001 * k, 0.0); }

SensingHistory history_to(int n, int depth, std::int64_t last) {
  SensingHistory h(n, depth);
  for (std::int64_t k = 0; k <= last; ++k) {
    std::vector<Vec3> p(n), v(n);
    for (int i = 0; i < n; ++i) {
      p[i] = pos(i, k);
      v[i] = vel(i, k);
    }
    h.record(k, p, v);
  }
  return h;
}

std::vector<int> all_agents(int n) {
  std::vector<int> c(n);
  for (int i = 0; i < n; ++i) c[i] = i;
  return c;
}

TEST(WorldSensing, APerfectSensorSeesTheTrueStatesWithinRange) {
  const int n = 30;
  const SensingHistory h = history_to(n, 0, 7);
  std::vector<SensedAgent> seen;
  const SensingSpec perfect;
  EXPECT_FALSE(perfect.active());
  for (int observer : {0, 13, 29}) {
    sense_agents(perfect, 1, ObserverKind::Sheep, h, observer, 7, 10.0, all_agents(n), &seen);
    std::vector<int> want;
    for (int j = 0; j < n; ++j)
      if (j != observer && (pos(j, 7) - pos(observer, 7)).norm() <= 10.0) want.push_back(j);
    ASSERT_EQ(seen.size(), want.size());
    for (std::size_t k = 0; k < want.size(); ++k) {
      EXPECT_EQ(seen[k].agent, want[k]);
      EXPECT_EQ(seen[k].p_m, pos(want[k], 7));
      EXPECT_EQ(seen[k].v_mps, vel(want[k], 7));
    }
  }
  // No range test with an infinite radius.
  sense_agents(perfect, 1, ObserverKind::Navigator, h, 0, 7, INFINITY, all_agents(n), &seen);
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(n - 1));
}

TEST(WorldSensing, DelayReturnsTheStateOfDStepsAgoAndTheInitialStateBefore) {
  const int n = 10, d = 4;
  SensingSpec s;
  s.delay_steps = d;
  std::vector<SensedAgent> seen;
  for (std::int64_t k = 0; k <= 12; ++k) {
    const SensingHistory h = history_to(n, d, k);
    const std::int64_t m = std::max<std::int64_t>(k - d, 0);
    EXPECT_EQ(h.measurement_step(k, d), m);
    sense_agents(s, 1, ObserverKind::Navigator, h, 9, k, INFINITY, all_agents(n), &seen);
    ASSERT_EQ(seen.size(), 9u);
    for (const SensedAgent& a : seen) {
      EXPECT_EQ(a.p_m, pos(a.agent, m));
      EXPECT_EQ(a.v_mps, vel(a.agent, m));
    }
  }
  // A step older than the buffer is an error, as is recording out of order.
  SensingHistory h = history_to(n, d, 10);
  EXPECT_THROW(h.p_m(0, 5), std::out_of_range);
  EXPECT_NO_THROW(h.p_m(0, 6));
  EXPECT_THROW(h.record(12, std::vector<Vec3>(n), std::vector<Vec3>(n)), std::logic_error);
  EXPECT_THROW(h.measurement_step(10, d + 1), std::out_of_range);
  EXPECT_GE(h.memory_bytes(), static_cast<std::size_t>((d + 1) * n * 49));
  EXPECT_LE(h.memory_bytes(), static_cast<std::size_t>(2 * (d + 1) * n * 49));
}

// Who is seen is decided on the true positions at the measurement step:
// with 100 m of position noise an agent at exactly R is always seen and one
// just beyond never.
TEST(WorldSensing, RangeIsJudgedOnTheTruePositions) {
  SensingHistory h(3, 0);
  h.record(0, {Vec3::Zero(), Vec3(10, 0, 0), Vec3(0, 10.000001, 0)}, std::vector<Vec3>(3, Vec3::Zero()));
  SensingSpec s;
  s.position_noise_m = 100;
  std::vector<SensedAgent> seen;
  sense_agents(s, 5, ObserverKind::Sheep, h, 0, 0, 10.0, all_agents(3), &seen);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].agent, 1);
  EXPECT_GT((seen[0].p_m - Vec3(10, 0, 0)).norm(), 1.0);  // but what is reported is noisy
}

TEST(WorldSensing, DeliveredAgentsAreNotSeen) {
  SensingHistory h(3, 0);
  h.record(0, {Vec3::Zero(), Vec3(1, 0, 0), Vec3(2, 0, 0)}, std::vector<Vec3>(3, Vec3::Zero()), {0, 1, 0});
  std::vector<SensedAgent> seen;
  sense_agents(SensingSpec{}, 5, ObserverKind::Navigator, h, 0, 0, 10.0, all_agents(3), &seen);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].agent, 2);
}

// 200,000 observations: each component's noise has mean 0 and the given
// standard deviation, the components are uncorrelated, and the dropout
// rate is its probability, each within 5 standard errors of the estimate.
TEST(WorldSensing, NoiseAndDropoutHaveTheGivenStatistics) {
  SensingSpec s;
  s.position_noise_m = 0.7;
  s.velocity_noise_mps = 0.2;
  s.dropout = 0.15;
  const int n = 200000;
  double sum[6] = {}, sum2[6] = {}, cross[6][6] = {};
  int kept = 0;
  const Vec3 p(1, 2, 3), v(-1, 0.5, 0);
  for (int i = 0; i < n; ++i) {
    SensedAgent a;
    if (!sense_agent(s, 77, ObserverKind::Sheep, i % 100, i / 100, i % 7, p, v, &a)) continue;
    ++kept;
    const Vec3 ep = (a.p_m - p) / s.position_noise_m, ev = (a.v_mps - v) / s.velocity_noise_mps;
    const double e[6] = {ep.x(), ep.y(), ep.z(), ev.x(), ev.y(), ev.z()};
    for (int c = 0; c < 6; ++c) {
      sum[c] += e[c];
      sum2[c] += e[c] * e[c];
    }
    for (int c = 0; c < 6; ++c)
      for (int c2 = c + 1; c2 < 6; ++c2) cross[c][c2] += e[c] * e[c2];
  }
  const double q = s.dropout;
  EXPECT_NEAR(1.0 - double(kept) / n, q, 5 * std::sqrt(q * (1 - q) / n));
  for (int c = 0; c < 6; ++c) {
    EXPECT_NEAR(sum[c] / kept, 0.0, 5 / std::sqrt(double(kept))) << c;
    // Var of the sample variance of unit normals: 2 / n.
    EXPECT_NEAR(sum2[c] / kept, 1.0, 5 * std::sqrt(2.0 / kept)) << c;
  }
  // Every pair of components (position with position, with velocity, ...).
  for (int c = 0; c < 6; ++c)
    for (int c2 = c + 1; c2 < 6; ++c2)
      EXPECT_NEAR(cross[c][c2] / kept, 0.0, 5 / std::sqrt(double(kept))) << c << " " << c2;
}

// A measurement depends only on its key: the same whatever else is observed,
// different for another observer, another step or another kind, and each
// component's noise stays put when another is switched off.
TEST(WorldSensing, DrawsDependOnlyOnTheirKeys) {
  SensingSpec s;
  s.position_noise_m = 1;
  s.velocity_noise_mps = 1;
  s.dropout = 0.2;
  const int n = 20;
  const SensingHistory h = history_to(n, 0, 3);
  std::vector<SensedAgent> all, some;
  sense_agents(s, 9, ObserverKind::Sheep, h, 4, 3, INFINITY, all_agents(n), &all);
  sense_agents(s, 9, ObserverKind::Sheep, h, 4, 3, INFINITY, {7, 11, 15}, &some);
  int matched = 0;
  for (const SensedAgent& a : some)
    for (const SensedAgent& b : all)
      if (a.agent == b.agent) {
        EXPECT_EQ(a.p_m, b.p_m);
        EXPECT_EQ(a.v_mps, b.v_mps);
        ++matched;
      }
  EXPECT_EQ(matched, static_cast<int>(some.size()));
  SensedAgent x, y;
  const Vec3 p(1, 1, 1), v(0, 0, 0);
  SensingSpec nodrop = s;
  nodrop.dropout = 0;
  sense_agent(nodrop, 9, ObserverKind::Sheep, 1, 2, 5, p, v, &x);
  sense_agent(nodrop, 9, ObserverKind::Sheep, 3, 2, 5, p, v, &y);
  EXPECT_NE(x.p_m, y.p_m);  // another observer
  sense_agent(nodrop, 9, ObserverKind::Sheep, 1, 2, 6, p, v, &y);
  EXPECT_NE(x.p_m, y.p_m);  // another step
  sense_agent(nodrop, 9, ObserverKind::Navigator, 1, 2, 5, p, v, &y);
  EXPECT_NE(x.p_m, y.p_m);  // another kind
  sense_agent(nodrop, 9, ObserverKind::Sheep, 1, 2, 5, p, v, &y);
  EXPECT_EQ(x.p_m, y.p_m);  // the same key
  SensingSpec vel_only = nodrop;
  vel_only.position_noise_m = 0;
  sense_agent(vel_only, 9, ObserverKind::Sheep, 1, 2, 5, p, v, &y);
  EXPECT_EQ(y.p_m, p);
  EXPECT_EQ(y.v_mps, x.v_mps);
  // Dropout keeps the noise of the observations it keeps.
  int same = 0, kept = 0;
  for (int j = 0; j < 500; ++j) {
    SensedAgent a, b;
    if (sense_agent(s, 9, ObserverKind::Sheep, 1, j, 5, p, v, &a)) {
      ++kept;
      sense_agent(nodrop, 9, ObserverKind::Sheep, 1, j, 5, p, v, &b);
      same += a.p_m == b.p_m;
    }
  }
  EXPECT_EQ(same, kept);
  EXPECT_LT(kept, 500);
}

TEST(WorldSensing, InvalidSpecsNameTheFieldAndTheRange) {
  SensingSpec s;
  EXPECT_EQ(sensing_spec_error(s), "");
  s.dropout = 1;
  EXPECT_EQ(sensing_spec_error(s), "dropout: must be in [0, 1)");
  s = SensingSpec{};
  s.delay_steps = -1;
  EXPECT_EQ(sensing_spec_error(s), "delay_steps: must be >= 0 [steps]");
  s = SensingSpec{};
  s.position_noise_m = -0.1;
  EXPECT_EQ(sensing_spec_error(s), "position_noise: must be finite and >= 0 [m]");
}

}  // namespace
}  // namespace skyherd
