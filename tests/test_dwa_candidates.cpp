// Motion candidates of the paper's navigator (section 4.2, "candidate
// generation"): the count and order worked out by hand from the parameters,
// the caps checked on every commanded acceleration over random start
// velocities, the accelerating segment's length, braking, and the rounding
// and deduplication of the durations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "controllers/dwa/candidates.hpp"

namespace skyherd {
namespace {

constexpr double kDt = 0.06;

// The paper scenario's navigator caps (scenarios/paper_dispersed.yaml).
MotionLimits paper_nav_limits() {
  MotionLimits l;
  l.v_max_hor_mps = 6.0;
  l.v_max_up_mps = 3.0;
  l.v_max_down_mps = 2.0;
  l.a_max_hor_mps2 = 3.0;
  l.a_max_up_mps2 = 2.0;
  l.a_max_down_mps2 = 2.0;
  return l;
}

// Caps with every up/down pair different, so a swapped sign shows.
MotionLimits asymmetric_limits() {
  MotionLimits l;
  l.v_max_hor_mps = 5.0;
  l.v_max_up_mps = 3.5;
  l.v_max_down_mps = 1.25;
  l.a_max_hor_mps2 = 2.5;
  l.a_max_up_mps2 = 2.75;
  l.a_max_down_mps2 = 1.0;
  return l;
}

DwaCandidateParams paper_candidate_params() {
  DwaCandidateParams p;
  p.n_headings = 12;
  p.hor_levels = {0.5, 1.0};
  p.vert_levels = {-1, 0, 1};
  p.accel_durations_s = {0.3, 2.0};
  return p;
}

// Own cap checks (not the library's), with an absolute rounding tolerance.
bool within(const Vec3& x, double hor, double up, double down, double tol) {
  return std::sqrt(x.x() * x.x() + x.y() * x.y()) <= hor + tol && x.z() <= up + tol &&
         x.z() >= -down - tol;
}
bool accel_ok(const MotionLimits& l, const Vec3& a) {
  return within(a, l.a_max_hor_mps2, l.a_max_up_mps2, l.a_max_down_mps2, 1e-9);
}
bool vel_ok(const MotionLimits& l, const Vec3& v) {
  return within(v, l.v_max_hor_mps, l.v_max_up_mps, l.v_max_down_mps, 1e-9);
}
double hor_norm(const Vec3& v) { return std::hypot(v.x(), v.y()); }

TEST(DwaCandidates, PaperParametersGiveZeroBrakeThenTheProductInOrder) {
  // 12 headings x 2 horizontal levels x 3 vertical levels x 2 durations
  // (0.3 s -> 5 steps, 2.0 s -> 33.3 -> 33 steps, both distinct) = 144,
  // plus zero and brake = 146.
  const MotionLimits lim = paper_nav_limits();
  const auto c = generate_candidates(paper_candidate_params(), lim, kDt, 2.0);
  ASSERT_EQ(c.size(), 146u);
  EXPECT_EQ(c[0].kind, Candidate::Kind::Zero);
  EXPECT_EQ(c[1].kind, Candidate::Kind::Brake);
  EXPECT_EQ(c[0].a_mps2, Vec3::Zero());
  EXPECT_EQ(c[1].a_mps2, Vec3::Zero());
  const double hor[] = {0.5, 1.0};
  const double ver[] = {-1, 0, 1};
  const int dur_steps[] = {5, 33};
  int idx = 2;
  for (int h = 0; h < 12; ++h) {
    const double th = 2.0 * M_PI * h / 12.0;  // headings 30 deg apart from +x
    for (double lh : hor)
      for (double lv : ver)
        for (int k : dur_steps) {
          SCOPED_TRACE(idx);
          const Candidate& x = c[idx++];
          EXPECT_EQ(x.kind, Candidate::Kind::Accelerate);
          EXPECT_NEAR(x.a_mps2.x(), lh * 3.0 * std::cos(th), 1e-12);
          EXPECT_NEAR(x.a_mps2.y(), lh * 3.0 * std::sin(th), 1e-12);
          EXPECT_NEAR(x.a_mps2.z(), lv * 2.0, 1e-12);
          EXPECT_NEAR(x.accel_duration_s, k * kDt, 1e-12);
        }
  }
}

TEST(DwaCandidates, CountAndVerticalScalingForAsymmetricCaps) {
  // 5 headings x 3 horizontal x 2 vertical x 2 distinct durations = 60, + 2.
  // Vertical -0.5 of a_max_down = -0.5; +1 of a_max_up = +2.75.
  DwaCandidateParams p;
  p.n_headings = 5;
  p.hor_levels = {0.25, 0.5, 1.0};
  p.vert_levels = {-0.5, 1.0};
  p.accel_durations_s = {0.3, 1.2};
  const MotionLimits lim = asymmetric_limits();
  const auto c = generate_candidates(p, lim, kDt, 1.2);
  ASSERT_EQ(c.size(), 62u);
  int n_down = 0, n_up = 0;
  for (size_t i = 2; i < c.size(); ++i) {
    const double z = c[i].a_mps2.z();
    if (std::abs(z - (-0.5)) < 1e-12) ++n_down;
    if (std::abs(z - 2.75) < 1e-12) ++n_up;
    // The horizontal magnitude is one of the levels times a_max_hor.
    const double m = hor_norm(c[i].a_mps2);
    EXPECT_TRUE(std::abs(m - 0.625) < 1e-12 || std::abs(m - 1.25) < 1e-12 ||
                std::abs(m - 2.5) < 1e-12)
        << i << " " << m;
  }
  EXPECT_EQ(n_down, 30);
  EXPECT_EQ(n_up, 30);
  // Second heading (72 deg), first level, first vertical, second duration:
  // index 2 + ((1*3 + 0)*2 + 0)*2 + 1 = 15.
  EXPECT_NEAR(c[15].a_mps2.x(), 0.625 * std::cos(72 * M_PI / 180), 1e-12);
  EXPECT_NEAR(c[15].a_mps2.y(), 0.625 * std::sin(72 * M_PI / 180), 1e-12);
  EXPECT_NEAR(c[15].a_mps2.z(), -0.5, 1e-12);
  EXPECT_NEAR(c[15].accel_duration_s, 20 * kDt, 1e-12);
}

TEST(DwaCandidates, DurationsAreRoundedToStepsClampedAndDeduplicated) {
  // Horizon 0.6 s = 10 steps. 0.01 s -> 0 steps -> clamped to 1;
  // 0.06 -> 1 (repeat); 0.08 -> 1.33 -> 1 (repeat); 0.1 -> 1.67 -> 2;
  // 0.3 -> 5; 0.33 -> 5.5 -> 6 (lround rounds half away from zero);
  // 5.0 -> 83 -> clamped to 10; 0.6 -> 10 (repeat).
  // Distinct, in first-seen order: 1, 2, 5, 6, 10.
  DwaCandidateParams p;
  p.n_headings = 1;
  p.hor_levels = {1.0};
  p.vert_levels = {0};
  p.accel_durations_s = {0.01, 0.06, 0.08, 0.1, 0.3, 0.33, 5.0, 0.6};
  const auto c = generate_candidates(p, paper_nav_limits(), kDt, 0.6);
  ASSERT_EQ(c.size(), 2u + 5u);
  const int want[] = {1, 2, 5, 6, 10};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(c[2 + i].accel_duration_s, want[i] * kDt, 1e-12) << i;
    // A whole number of steps.
    const double k = c[2 + i].accel_duration_s / kDt;
    EXPECT_NEAR(k, std::round(k), 1e-9);
  }
}

TEST(DwaCandidates, ZeroCommandsNothing) {
  const MotionLimits lim = paper_nav_limits();
  const Candidate z{Candidate::Kind::Zero, Vec3::Zero(), 0};
  for (const Vec3& v : {Vec3(0, 0, 0), Vec3(4, -3, 1), Vec3(-1, 2, -2)})
    for (int j = 0; j < 40; ++j) EXPECT_EQ(candidate_acceleration(z, j * kDt, v, lim, kDt, kDt), Vec3::Zero());
}

// Property: from any velocity within the caps, every candidate's schedule
// commands accelerations within the acceleration caps and keeps v + a dt
// within the velocity caps, at every step of the horizon.
void check_caps_property(const MotionLimits& lim, const DwaCandidateParams& prm,
                         double horizon_s, unsigned seed) {
  const auto cands = generate_candidates(prm, lim, kDt, horizon_s);
  const int H = static_cast<int>(std::lround(horizon_s / kDt));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int checks = 0;
  for (int trial = 0; trial < 300; ++trial) {
    // Uniform in the horizontal disc and the vertical interval; every tenth
    // start sits exactly on the boundary of the caps.
    const double r = trial % 10 == 0 ? lim.v_max_hor_mps : lim.v_max_hor_mps * std::sqrt(u01(rng));
    const double th = 2 * M_PI * u01(rng);
    double vz = -lim.v_max_down_mps + (lim.v_max_up_mps + lim.v_max_down_mps) * u01(rng);
    if (trial % 20 == 0) vz = lim.v_max_up_mps;
    if (trial % 20 == 10) vz = -lim.v_max_down_mps;
    const Vec3 v0(r * std::cos(th), r * std::sin(th), vz);
    ASSERT_TRUE(vel_ok(lim, v0));
    for (size_t k = 0; k < cands.size(); ++k) {
      Vec3 v = v0;
      for (int j = 0; j < H; ++j) {
        const Vec3 a = candidate_acceleration(cands[k], j * kDt, v, lim, kDt, kDt);
        ASSERT_TRUE(accel_ok(lim, a)) << "trial " << trial << " cand " << k << " step " << j
                                      << " v " << v.transpose() << " a " << a.transpose();
        v += a * kDt;
        ASSERT_TRUE(vel_ok(lim, v)) << "trial " << trial << " cand " << k << " step " << j
                                    << " v " << v.transpose();
        ++checks;
      }
    }
  }
  EXPECT_GT(checks, 100000);
}

TEST(DwaCandidates, EveryScheduleStaysWithinTheCapsPaperLimits) {
  check_caps_property(paper_nav_limits(), paper_candidate_params(), 2.0, 1);
}

TEST(DwaCandidates, EveryScheduleStaysWithinTheCapsAsymmetricLimits) {
  DwaCandidateParams p;
  p.n_headings = 7;
  p.hor_levels = {0.3, 1.0};
  p.vert_levels = {-1, -0.4, 0.6, 1};
  p.accel_durations_s = {0.06, 0.9, 3.0};
  check_caps_property(asymmetric_limits(), p, 3.0, 2);
}

TEST(DwaCandidates, AcceleratingSegmentLastsExactlyNAccStepsThenHoldsVelocity) {
  // From rest, with a sampled acceleration that no velocity cap cuts within
  // k steps (0.5 * 3 m/s^2 for 7 steps of 0.06 s reaches 0.63 m/s < 6):
  // a = sampled for steps 0..k-1, then exactly 0, and v held bit for bit.
  DwaCandidateParams p;
  p.n_headings = 4;
  p.hor_levels = {0.5};
  p.vert_levels = {1};
  p.accel_durations_s = {0.42};  // 7 steps
  const MotionLimits lim = paper_nav_limits();
  const auto c = generate_candidates(p, lim, kDt, 2.0);
  ASSERT_EQ(c.size(), 6u);
  for (size_t k = 2; k < c.size(); ++k) {
    Vec3 v = Vec3::Zero();
    int accelerating = 0;
    Vec3 v_held;
    for (int j = 0; j < 33; ++j) {
      const Vec3 a = candidate_acceleration(c[k], j * kDt, v, lim, kDt, kDt);
      if (j < 7) {
        EXPECT_NEAR((a - c[k].a_mps2).norm(), 0, 1e-12) << k << " step " << j;
        if (a != Vec3::Zero()) ++accelerating;
      } else {
        EXPECT_EQ(a, Vec3::Zero()) << k << " step " << j;
      }
      v += a * kDt;
      if (j == 6) v_held = v;
      if (j > 6) { EXPECT_EQ(v, v_held) << k << " step " << j; }
    }
    EXPECT_EQ(accelerating, 7);
    // v after 7 steps of a: 7 * dt * a = 0.42 a.
    EXPECT_NEAR((v - 0.42 * c[k].a_mps2).norm(), 0, 1e-12);
  }
}

TEST(DwaCandidates, AccelerationIsCutAtTheVelocityCap) {
  // Horizontal speed 5.9 along +x with +x at 3 m/s^2: v + a dt = 6.08 > 6, so
  // the command is cut to (6 - 5.9) / 0.06 = 1.6667 m/s^2, then 0 at the cap.
  const MotionLimits lim = paper_nav_limits();
  const Candidate c{Candidate::Kind::Accelerate, Vec3(3, 0, 2), 2.0};
  Vec3 v(5.9, 0, 2.95);
  const Vec3 a = candidate_acceleration(c, 0, v, lim, kDt, kDt);
  EXPECT_NEAR(a.x(), 0.1 / kDt, 1e-9);
  EXPECT_NEAR(a.y(), 0, 1e-12);
  EXPECT_NEAR(a.z(), 0.05 / kDt, 1e-9);  // climb cut at 3 m/s
  v += a * kDt;
  const Vec3 a2 = candidate_acceleration(c, kDt, v, lim, kDt, kDt);
  EXPECT_NEAR(a2.norm(), 0, 1e-9);
}

TEST(DwaCandidates, BrakeReducesSpeedMonotonicallyToZero) {
  // Braking decelerates against the velocity at the caps: the horizontal
  // speed falls by a_max_hor dt = 0.15 m/s per step and |v_z| by
  // a_max_up dt = 0.165 (descending) or a_max_down dt = 0.06 (climbing),
  // until the last step stops. Start (3, -4, 1.45): horizontal speed 5
  // -> ceil(5 / 0.15) = 34 steps; climbing 1.45 m/s -> ceil(1.45 / 0.06) = 25.
  const MotionLimits lim = asymmetric_limits();
  const Candidate brake{Candidate::Kind::Brake, Vec3::Zero(), 0};
  struct Case {
    Vec3 v0;
    int hor_steps, ver_steps;
  };
  // (-0.3, 0.4, -1.2): horizontal 0.5 -> ceil(0.5 / 0.15) = 4 steps;
  // descending 1.2 m/s -> ceil(1.2 / 0.165) = 8 steps.
  for (const Case& cs : {Case{Vec3(3, -4, 1.45), 34, 25}, Case{Vec3(-0.3, 0.4, -1.2), 4, 8},
                         Case{Vec3(0, 0, 0), 0, 0}}) {
    SCOPED_TRACE(cs.v0.transpose());
    Vec3 v = cs.v0;
    const Vec3 dir = Vec3(cs.v0.x(), cs.v0.y(), 0).normalized();
    for (int j = 0; j < 60; ++j) {
      const Vec3 a = candidate_acceleration(brake, j * kDt, v, lim, kDt, kDt);
      ASSERT_TRUE(accel_ok(lim, a));
      const Vec3 vn = v + a * kDt;
      EXPECT_LE(hor_norm(vn), hor_norm(v) + 1e-15) << j;
      EXPECT_LE(std::abs(vn.z()), std::abs(v.z()) + 1e-15) << j;
      // The horizontal direction is kept (no sideways component).
      if (hor_norm(vn) > 1e-9) {
        EXPECT_NEAR(vn.x() * dir.y() - vn.y() * dir.x(), 0, 1e-12) << j;
      }
      const double want_hor = std::max(0.0, hor_norm(cs.v0) - (j + 1) * 2.5 * kDt);
      EXPECT_NEAR(hor_norm(vn), want_hor, 1e-9) << j;
      if (j + 1 < cs.hor_steps) { EXPECT_GT(hor_norm(vn), 1e-9) << j; }
      if (j + 1 < cs.ver_steps) { EXPECT_GT(std::abs(vn.z()), 1e-9) << j; }
      v = vn;
      if (j + 1 >= cs.hor_steps) { EXPECT_NEAR(hor_norm(v), 0, 1e-12) << j; }
      if (j + 1 >= cs.ver_steps) { EXPECT_NEAR(v.z(), 0, 1e-12) << j; }
    }
  }
}

}  // namespace
}  // namespace skyherd
