// Tests of engine/: explicit Euler, Bullet's contacts against brute force,
// ground contacts, the contact log, the bounce mode and determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "core/errors.hpp"
#include "core/rng.hpp"
#include "engine/physics_world.hpp"

namespace skyherd {
namespace {

constexpr double kDt = 0.06;

WorldState make_state(const std::vector<Vec3>& p, const std::vector<Vec3>& v) {
  WorldState s;
  s.n_sheep = static_cast<int>(p.size()) - 1;
  s.p_m = p;
  s.v_mps = v;
  return s;
}

EngineConfig make_config(const WorldState& s, double r_m, ContactResponse resp = ContactResponse::None) {
  EngineConfig c;
  c.dt_s = kDt;
  c.r_indiv_m = r_m;
  c.n_sheep = s.n_sheep;
  c.response = resp;
  return c;
}

// Brute-force contacts: every pair with |pi - pj| < 2r, every agent with
// z < r, sorted by (a, b) with kGround = -1 as b.
std::vector<Contact> brute_force_contacts(const std::vector<Vec3>& p, double r) {
  std::vector<Contact> out;
  const int n = static_cast<int>(p.size());
  for (int i = 0; i < n; ++i) {
    if (p[i].z() < r) out.push_back({i, kGround, r - p[i].z()});
    for (int j = i + 1; j < n; ++j) {
      const double d = (p[i] - p[j]).norm();
      if (d < 2 * r) out.push_back({i, j, 2 * r - d});
    }
  }
  std::sort(out.begin(), out.end(), [](const Contact& x, const Contact& y) {
    return std::tie(x.a, x.b) < std::tie(y.a, y.b);
  });
  return out;
}

void expect_same_contacts(const std::vector<Contact>& got, const std::vector<Contact>& want,
                          const char* where) {
  ASSERT_EQ(got.size(), want.size()) << where;
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].a, want[k].a) << where << " contact " << k;
    EXPECT_EQ(got[k].b, want[k].b) << where << " contact " << k;
    EXPECT_NEAR(got[k].depth_m, want[k].depth_m, 1e-9) << where << " contact " << k;
  }
}

// ---------------------------------------------------------------- Euler

TEST(Engine, ExplicitEulerMatchesClosedFormForConstantAcceleration) {
  const std::vector<Vec3> p0 = {{1, 2, 30}, {-50, 7, 40}, {100, -100, 20}};
  const std::vector<Vec3> v0 = {{0.5, -0.25, 0.1}, {-1, 2, 0}, {3, 0, -0.2}};
  const std::vector<Vec3> a = {{0.01, 0.02, -0.003}, {-0.05, 0, 0.004}, {0, 0.1, 0.0005}};
  WorldState s = make_state(p0, v0);
  PhysicsWorld w(make_config(s, 0.5), s);
  for (int k = 1; k <= 1000; ++k) {
    w.step(a, &s);
    ASSERT_EQ(s.step, k);
    for (int i = 0; i < 3; ++i) {
      // p(k) = p0 + v0 k dt + a dt^2 k (k - 1) / 2, v(k) = v0 + a k dt.
      const Vec3 p_want = p0[i] + v0[i] * (k * kDt) + a[i] * (kDt * kDt * k * (k - 1) / 2.0);
      const Vec3 v_want = v0[i] + a[i] * (k * kDt);
      for (int c = 0; c < 3; ++c) {
        ASSERT_NEAR(s.p_m[i][c], p_want[c], 1e-9 * std::max(1.0, std::abs(p_want[c])))
            << "agent " << i << " axis " << c << " step " << k;
        ASSERT_NEAR(s.v_mps[i][c], v_want[c], 1e-9 * std::max(1.0, std::abs(v_want[c])))
            << "agent " << i << " axis " << c << " step " << k;
      }
    }
  }
}

// Bullet's float build drifts here (60.00055 m); both modes must not. In
// bounce mode the position comes from Bullet's own integrator, so this also
// checks that the float64 build is the one linked.
TEST(Engine, ThousandStepsAtOneMetrePerSecondGiveSixtyMetres) {
  for (ContactResponse resp : {ContactResponse::None, ContactResponse::Bounce}) {
    WorldState s = make_state({{0, 0, 50}, {0, 100, 50}}, {{1, 0, 0}, {0, 0, 0}});
    PhysicsWorld w(make_config(s, 0.5, resp), s);
    const std::vector<Vec3> a(2, Vec3::Zero());
    for (int k = 0; k < 1000; ++k) w.step(a, &s);
    EXPECT_NEAR(s.p_m[0].x(), 60.0, 1e-9) << "bounce=" << (resp == ContactResponse::Bounce);
    EXPECT_EQ(s.p_m[0].y(), 0.0);
    EXPECT_EQ(s.p_m[0].z(), 50.0);
    EXPECT_EQ(s.v_mps[0].x(), 1.0);
  }
}

// ------------------------------------------------- contacts vs brute force

std::vector<Vec3> random_box(Rng& rng, int n, double side_m, double z_min_m) {
  std::vector<Vec3> p(n);
  for (Vec3& x : p)
    x = Vec3(rng.uniform(0, side_m), rng.uniform(0, side_m), rng.uniform(z_min_m, z_min_m + side_m));
  return p;
}

TEST(Engine, ContactsOfDenseRandomConfigurationsEqualBruteForce) {
  const double r = 0.5;
  std::size_t total_pairs = 0, total_ground = 0;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    Rng rng(seed);
    const int n = 300 + 50 * static_cast<int>(seed);  // 350..550 agents
    // 11-17 % of the box volume is sphere: hundreds of touching pairs; the
    // box starts below z = r so some agents touch the ground.
    const std::vector<Vec3> p = random_box(rng, n, 12.0, 0.1);
    WorldState s = make_state(p, std::vector<Vec3>(n, Vec3::Zero()));
    PhysicsWorld w(make_config(s, r), s);
    const std::vector<Contact> want = brute_force_contacts(p, r);
    expect_same_contacts(w.contacts(), want, "initial");
    for (const Contact& c : want) (c.b == kGround ? total_ground : total_pairs)++;
  }
  // The check is only meaningful if there was much to find.
  EXPECT_GT(total_pairs, 1000u);
  EXPECT_GT(total_ground, 20u);
}

// Moving configurations exercise Bullet's persistent state (pair cache, kept
// manifold points): every step must still equal brute force at the new
// positions, in both modes.
TEST(Engine, ContactsWhileMovingEqualBruteForceEveryStep) {
  const double r = 0.5;
  for (ContactResponse resp : {ContactResponse::None, ContactResponse::Bounce}) {
    for (std::uint64_t seed : {11u, 12u, 13u}) {
      Rng rng(seed);
      const int n = 300;
      std::vector<Vec3> v(n);
      for (Vec3& x : v) x = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
      WorldState s = make_state(random_box(rng, n, 10.0, 0.2), v);
      PhysicsWorld w(make_config(s, r, resp), s);
      std::vector<Vec3> a(n);
      std::size_t seen = 0;
      for (int k = 0; k < 40; ++k) {
        for (Vec3& x : a) x = Vec3(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
        w.step(a, &s);
        const std::vector<Contact> want = brute_force_contacts(s.p_m, r);
        seen += want.size();
        expect_same_contacts(w.contacts(), want, resp == ContactResponse::Bounce ? "bounce" : "none");
        if (HasFatalFailure()) return;
      }
      EXPECT_GT(seen, 1000u);
    }
  }
}

TEST(Engine, PairThresholdAndOrdering) {
  const double r = 0.5;
  // Touching by 1e-6 m: (0,2), (1,ground), (4,ground); by 2e-3 m: (1,4);
  // missing by 1e-6 m: (3,5). Sorted by (a, b) with kGround = -1, an agent's
  // ground contact comes before its pairs: (0,2), (1,kGround), (1,4), (4,kGround).
  const std::vector<Vec3> p = {{0, 0, 10},
                               {5, 0, r - 1e-6},
                               {2 * r - 1e-6, 0, 10},
                               {20, 0, 10},
                               {5 + 2 * r - 2e-3, 0, r - 1e-6},
                               {20 + 2 * r + 1e-6, 0, 10}};
  WorldState s = make_state(p, std::vector<Vec3>(p.size(), Vec3::Zero()));
  PhysicsWorld w(make_config(s, r), s);
  const std::vector<Contact>& c = w.contacts();
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(std::tie(c[0].a, c[0].b), std::make_tuple(0, 2));
  EXPECT_NEAR(c[0].depth_m, 1e-6, 1e-12);
  EXPECT_EQ(std::tie(c[1].a, c[1].b), std::make_tuple(1, kGround));
  EXPECT_NEAR(c[1].depth_m, 1e-6, 1e-12);
  EXPECT_EQ(std::tie(c[2].a, c[2].b), std::make_tuple(1, 4));
  EXPECT_NEAR(c[2].depth_m, 2e-3, 1e-12);
  EXPECT_EQ(std::tie(c[3].a, c[3].b), std::make_tuple(4, kGround));
  EXPECT_NEAR(c[3].depth_m, 1e-6, 1e-12);
}

// Bullet keeps a pair's manifold point across steps and, when the pair no
// longer generates one, only re-projects the old point on its old normal.
// Here agent 1 slides 0.01 m sideways (less than Bullet's breaking threshold,
// so the old point survives) and ends 1e-5 m apart: the old normal measures
// x - 2r = -4e-5 m, a contact that does not exist. Brute force says none.
TEST(Engine, NoContactFromAPointBulletKeptFromTheLastStep) {
  for (ContactResponse resp : {ContactResponse::None, ContactResponse::Bounce}) {
    const double r = 0.5;
    WorldState s = make_state({{0, 0, 10}, {2 * r - 1e-5, 0, 10}}, {{0, 0, 0}, {0, 0, 0}});
    PhysicsWorld w(make_config(s, r, resp), s);
    ASSERT_EQ(w.contacts().size(), 1u);
    const double y_m = 0.01;
    const double x_m = std::sqrt((2 * r + 1e-5) * (2 * r + 1e-5) - y_m * y_m);
    // Velocities that carry agent 1 there in one step (agent 0 at rest).
    s.v_mps[1] = (Vec3(x_m, y_m, 10) - s.p_m[1]) / kDt;
    const std::vector<Vec3> a(2, Vec3::Zero());
    w.step(a, &s);
    if (resp == ContactResponse::Bounce) {
      // Bullet's solver saw the touching pair and pushed; the check below is
      // against the positions it produced.
      expect_same_contacts(w.contacts(), brute_force_contacts(s.p_m, r), "bounce");
    } else {
      EXPECT_NEAR((s.p_m[1] - s.p_m[0]).norm(), 2 * r + 1e-5, 1e-12);
      EXPECT_TRUE(w.contacts().empty()) << "depth " << w.contacts()[0].depth_m;
    }
  }
}

// ------------------------------------------------------------------ ground

TEST(Engine, GroundContactJustBelowAndNotJustAboveRadius) {
  const double r = 0.5;
  {
    WorldState s = make_state({{3, 4, r - 1e-6}, {20, 0, 10}}, {{0, 0, 0}, {0, 0, 0}});
    PhysicsWorld w(make_config(s, r), s);
    ASSERT_EQ(w.contacts().size(), 1u);
    EXPECT_EQ(w.contacts()[0].a, 0);
    EXPECT_EQ(w.contacts()[0].b, kGround);
    EXPECT_NEAR(w.contacts()[0].depth_m, 1e-6, 1e-12);
  }
  {
    WorldState s = make_state({{3, 4, r + 1e-6}, {20, 0, 10}}, {{0, 0, 0}, {0, 0, 0}});
    PhysicsWorld w(make_config(s, r), s);
    EXPECT_TRUE(w.contacts().empty());
  }
  {
    // Descending at 0.1 m/s from r + 0.031 m: z = r + 0.031 - 0.006 k, so the
    // first contact is at step 6 with depth 0.005 m, the deepest point of the
    // sphere being the one below its centre wherever it is in x, y.
    WorldState s = make_state({{-123.4, 56.7, r + 0.031}, {20, 0, 10}}, {{0.2, 0, -0.1}, {0, 0, 0}});
    PhysicsWorld w(make_config(s, r), s);
    const std::vector<Vec3> a(2, Vec3::Zero());
    for (int k = 1; k <= 5; ++k) {
      w.step(a, &s);
      EXPECT_TRUE(w.contacts().empty()) << "step " << k;
    }
    w.step(a, &s);
    ASSERT_EQ(w.contacts().size(), 1u);
    EXPECT_EQ(w.contacts()[0].b, kGround);
    EXPECT_NEAR(w.contacts()[0].depth_m, 0.005, 1e-9);
  }
}

// -------------------------------------------------------------- ContactLog

TEST(ContactLog, BeginEndAndMaxDepthOfHandMadeSequence) {
  ContactLog log;
  log.observe(0, {{0, 1, 0.1}});
  log.observe(1, {{0, 1, 0.3}, {2, kGround, 0.05}});
  log.observe(2, {{0, 1, 0.2}, {0, 2, 0.4}, {2, kGround, 0.07}});
  log.observe(3, {{0, 2, 0.1}});
  log.observe(4, {{0, 1, 0.05}});  // the pair touches again: a new event
  log.close(5);
  const std::vector<ContactEvent>& e = log.events();
  ASSERT_EQ(e.size(), 4u);
  struct Want {
    int a, b;
    std::int64_t begin, end;
    double depth;
  };
  const Want want[] = {{0, 1, 0, 3, 0.3}, {2, kGround, 1, 3, 0.07}, {0, 2, 2, 4, 0.4}, {0, 1, 4, 5, 0.05}};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(e[k].a, want[k].a) << k;
    EXPECT_EQ(e[k].b, want[k].b) << k;
    EXPECT_EQ(e[k].begin_step, want[k].begin) << k;
    EXPECT_EQ(e[k].end_step, want[k].end) << k;
    EXPECT_DOUBLE_EQ(e[k].max_depth_m, want[k].depth) << k;
  }
}

// New events that sort before and after an open one must be merged into the
// open list in order, or the next steps would mismatch them.
TEST(ContactLog, NewEventsAroundAnOpenOneStayMatched) {
  ContactLog log;
  log.observe(10, {{1, 2, 0.1}});
  log.observe(11, {{0, 1, 0.2}, {1, 2, 0.1}, {3, 4, 0.3}});
  log.observe(12, {{0, 1, 0.25}, {3, 4, 0.35}});
  EXPECT_EQ(log.events().size(), 3u);
  EXPECT_EQ(log.events()[0].end_step, 12);  // (1,2)
  EXPECT_EQ(log.events()[1].end_step, -1);  // (0,1) still open
  EXPECT_EQ(log.events()[2].end_step, -1);  // (3,4) still open
  log.observe(13, {});
  const std::vector<ContactEvent>& e = log.events();
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(std::tie(e[1].a, e[1].b, e[1].begin_step, e[1].end_step), std::make_tuple(0, 1, std::int64_t{11}, std::int64_t{13}));
  EXPECT_EQ(std::tie(e[2].a, e[2].b, e[2].begin_step, e[2].end_step), std::make_tuple(3, 4, std::int64_t{11}, std::int64_t{13}));
  EXPECT_DOUBLE_EQ(e[1].max_depth_m, 0.25);
  EXPECT_DOUBLE_EQ(e[2].max_depth_m, 0.35);
}

TEST(ContactLog, RejectsUnsortedContacts) {
  ContactLog log;
  EXPECT_THROW(log.observe(0, {{0, 2, 0.1}, {0, 1, 0.1}}), std::invalid_argument);
  EXPECT_THROW(log.observe(0, {{0, 1, 0.1}, {0, 1, 0.1}}), std::invalid_argument);
}

TEST(ContactLog, FollowsTheEngineOverARun) {
  // Two agents pass through each other in detection mode: one event, from
  // the first step closer than 2r to the first step apart again.
  const double r = 0.5;
  WorldState s = make_state({{-2.005, 0, 10}, {2.005, 0, 10}}, {{0.5, 0, 0}, {-0.5, 0, 0}});
  PhysicsWorld w(make_config(s, r), s);
  ContactLog log;
  log.observe(s.step, w.contacts());
  const std::vector<Vec3> a(2, Vec3::Zero());
  for (int k = 0; k < 200; ++k) {
    w.step(a, &s);
    log.observe(s.step, w.contacts());
  }
  log.close(s.step + 1);
  ASSERT_EQ(log.events().size(), 1u);
  // Centres 4.01 m apart closing by 0.06 m per step: distance |4.01 - 0.06 k|,
  // below 2r = 1 m from k = 51 (k > 50.17) until k = 84 (k >= 83.5).
  EXPECT_EQ(log.events()[0].begin_step, 51);
  EXPECT_EQ(log.events()[0].end_step, 84);
  EXPECT_NEAR(log.events()[0].max_depth_m, 2 * r - 0.01, 1e-9);  // closest at k = 67: 0.01 m
}

// ------------------------------------------------------------------ bounce

// Centres 4.01 m apart closing by 0.06 m per step: 1.01 m at step 50, then
// 0.95 m, overlapping by 0.05 m, at step 51 unless something stops them.
double min_distance_head_on(ContactResponse resp, WorldState* out) {
  const double r = 0.5;
  WorldState s = make_state({{-2.005, 0, 10}, {2.005, 0, 10}}, {{0.5, 0, 0}, {-0.5, 0, 0}});
  PhysicsWorld w(make_config(s, r, resp), s);
  const std::vector<Vec3> a(2, Vec3::Zero());
  double d_min = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 300; ++k) {
    w.step(a, &s);
    d_min = std::min(d_min, (s.p_m[0] - s.p_m[1]).norm());
  }
  *out = s;
  return d_min;
}

TEST(Engine, BounceKeepsHeadOnAgentsApartAndSeparatesThem) {
  const double r = 0.5;
  WorldState s;
  const double d_min = min_distance_head_on(ContactResponse::Bounce, &s);
  // Detection is discrete: the pair can close by at most the relative speed
  // times dt (1 m/s x 0.06 s) before Bullet sees and resolves the contact.
  EXPECT_GT(d_min, 2 * r - 1.0 * kDt - 1e-9);
  // They separate: moving apart, outside contact at the end, each with
  // e = 0.5 times its approach speed (0.25 m/s), along x only.
  EXPECT_LT(s.v_mps[0].x(), 0);
  EXPECT_GT(s.v_mps[1].x(), 0);
  EXPECT_NEAR(s.v_mps[0].x(), -0.25, 1e-9);
  EXPECT_NEAR(s.v_mps[1].x(), 0.25, 1e-9);
  EXPECT_NEAR(s.v_mps[0].y(), 0, 1e-12);
  EXPECT_NEAR(s.v_mps[0].z(), 0, 1e-12);
  EXPECT_GT((s.p_m[0] - s.p_m[1]).norm(), 2 * r + 1.0);
  // Momentum is conserved by the contact (equal masses, no other forces).
  EXPECT_NEAR(s.v_mps[0].x() + s.v_mps[1].x(), 0, 1e-12);

  // The same setup without response passes straight through: the bounce
  // assertions above are not true by construction.
  WorldState s_none;
  EXPECT_LT(min_distance_head_on(ContactResponse::None, &s_none), 0.1);
  EXPECT_GT(s_none.p_m[0].x(), s_none.p_m[1].x());
}

TEST(Engine, BounceOffTheGround) {
  const double r = 0.5;
  // Falling at 1 m/s from z = 2.01 m: z = 2.01 - 0.06 k, 0.45 m (0.05 m into
  // the ground) at step 26 unless something stops it.
  WorldState s = make_state({{0, 0, 2.01}, {50, 0, 10}}, {{0, 0, -1}, {0, 0, 0}});
  PhysicsWorld w(make_config(s, r, ContactResponse::Bounce), s);
  const std::vector<Vec3> a(2, Vec3::Zero());
  double z_min = 1e9;
  for (int k = 0; k < 200; ++k) {
    w.step(a, &s);
    z_min = std::min(z_min, s.p_m[0].z());
  }
  EXPECT_GT(z_min, r - 1.0 * kDt - 1e-9);
  EXPECT_NEAR(s.v_mps[0].z(), 0.5, 1e-9);  // e = 0.5 of 1 m/s, upward
  EXPECT_GT(s.p_m[0].z(), r);
}

TEST(Engine, BounceWithoutContactsEqualsDetectionMode) {
  Rng rng(77);
  const int n = 60;
  std::vector<Vec3> p(n), v(n);
  // A lattice 10 m apart, far above the ground, slow: nothing ever touches.
  for (int i = 0; i < n; ++i) {
    p[i] = Vec3(10.0 * (i % 8), 10.0 * (i / 8), 40) + Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    v[i] = Vec3(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.2, 0.2));
  }
  WorldState s_none = make_state(p, v), s_bounce = make_state(p, v);
  PhysicsWorld w_none(make_config(s_none, 0.5), s_none);
  PhysicsWorld w_bounce(make_config(s_bounce, 0.5, ContactResponse::Bounce), s_bounce);
  std::vector<Vec3> a(n);
  for (int k = 0; k < 500; ++k) {
    for (Vec3& x : a) x = Vec3(rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), rng.uniform(-0.02, 0.02));
    w_none.step(a, &s_none);
    w_bounce.step(a, &s_bounce);
    ASSERT_TRUE(w_none.contacts().empty());
    ASSERT_TRUE(w_bounce.contacts().empty());
    for (int i = 0; i < n; ++i) {
      ASSERT_NEAR((s_none.p_m[i] - s_bounce.p_m[i]).norm(), 0, 1e-12) << "agent " << i << " step " << k;
      ASSERT_NEAR((s_none.v_mps[i] - s_bounce.v_mps[i]).norm(), 0, 1e-12) << "agent " << i << " step " << k;
    }
  }
  // The agents did move (the comparison is not between two frozen states).
  EXPECT_GT((s_none.p_m[0] - p[0]).norm(), 1.0);
}

// ------------------------------------------------------------- determinism

bool same_bits(const std::vector<Vec3>& x, const std::vector<Vec3>& y) {
  return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(Vec3)) == 0;
}

TEST(Engine, SameInputGivesSameBitsInBothModes) {
  for (ContactResponse resp : {ContactResponse::None, ContactResponse::Bounce}) {
    Rng init(5);
    const int n = 200;
    std::vector<Vec3> v(n);
    for (Vec3& x : v) x = Vec3(init.uniform(-1, 1), init.uniform(-1, 1), init.uniform(-1, 1));
    const WorldState s0 = make_state(random_box(init, n, 8.0, 0.2), v);
    // Two worlds in lockstep, the second built after the first so that
    // Bullet's allocations land at different addresses.
    WorldState s1 = s0, s2 = s0;
    PhysicsWorld w1(make_config(s1, 0.5, resp), s1);
    PhysicsWorld w2(make_config(s2, 0.5, resp), s2);
    Rng acc(6);
    std::vector<Vec3> a(n);
    std::size_t n_contacts = 0;
    for (int k = 0; k < 200; ++k) {
      for (Vec3& x : a) x = Vec3(acc.uniform(-1, 1), acc.uniform(-1, 1), acc.uniform(-1, 1));
      w1.step(a, &s1);
      w2.step(a, &s2);
      ASSERT_TRUE(same_bits(s1.p_m, s2.p_m)) << "step " << k;
      ASSERT_TRUE(same_bits(s1.v_mps, s2.v_mps)) << "step " << k;
      const auto& c1 = w1.contacts();
      const auto& c2 = w2.contacts();
      ASSERT_EQ(c1.size(), c2.size());
      for (std::size_t j = 0; j < c1.size(); ++j) {
        ASSERT_EQ(std::tie(c1[j].a, c1[j].b), std::tie(c2[j].a, c2[j].b));
        ASSERT_EQ(std::memcmp(&c1[j].depth_m, &c2[j].depth_m, sizeof(double)), 0);
      }
      n_contacts += c1.size();
    }
    EXPECT_GT(n_contacts, 100u);  // bounce mode did resolve contacts
  }
}

// ------------------------------------------------------------------ errors

TEST(Engine, RejectsBadInput) {
  WorldState s = make_state({{0, 0, 10}, {5, 0, 10}}, {{0, 0, 0}, {0, 0, 0}});
  EngineConfig bad = make_config(s, 0.5);
  bad.dt_s = 0;
  EXPECT_THROW(PhysicsWorld(bad, s), std::invalid_argument);
  bad = make_config(s, 0.5);
  bad.n_sheep = 3;
  EXPECT_THROW(PhysicsWorld(bad, s), std::invalid_argument);

  PhysicsWorld w(make_config(s, 0.5), s);
  EXPECT_THROW(w.step(std::vector<Vec3>(1, Vec3::Zero()), &s), std::invalid_argument);
  std::vector<Vec3> a(2, Vec3::Zero());
  a[1].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(w.step(a, &s), NonFiniteError);
}

}  // namespace
}  // namespace skyherd
