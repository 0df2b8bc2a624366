// world/obstacles.hpp: exact distances (by hand, and their normals against
// the numerical gradient), the grid queries against a scan of every
// obstacle, the segment query against dense sampling, the avoidance term by
// hand and in a closed loop with the caps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "agents/caps.hpp"
#include "core/integrator.hpp"
#include "core/rng.hpp"
#include "world/obstacles.hpp"

namespace skyherd {
namespace {

ObstacleSpec box(Vec3 c, Vec3 h, double yaw_deg, std::string name = "") {
  ObstacleSpec s;
  s.name = std::move(name);
  s.kind = ObstacleKind::Box;
  s.center_m = c;
  s.half_extents_m = h;
  s.yaw_deg = yaw_deg;
  return s;
}
ObstacleSpec cylinder(Vec3 base, double r, double height) {
  ObstacleSpec s;
  s.kind = ObstacleKind::Cylinder;
  s.center_m = base;
  s.radius_m = r;
  s.height_m = height;
  return s;
}
ObstacleSpec sphere(Vec3 c, double r) {
  ObstacleSpec s;
  s.kind = ObstacleKind::Sphere;
  s.center_m = c;
  s.radius_m = r;
  return s;
}

// Random obstacles of every kind over a 100 m x 100 m ground patch.
std::vector<ObstacleSpec> random_obstacles(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<ObstacleSpec> v;
  for (int k = 0; k < n; ++k) {
    const Vec3 c(rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(0, 30));
    switch (k % 3) {
      case 0:
        v.push_back(box(c, Vec3(rng.uniform(0.3, 6), rng.uniform(0.3, 6), rng.uniform(0.3, 15)),
                        rng.uniform(-180, 180)));
        break;
      case 1: v.push_back(cylinder(Vec3(c.x(), c.y(), 0), rng.uniform(0.2, 3), rng.uniform(5, 50))); break;
      default: v.push_back(sphere(c, rng.uniform(0.3, 5))); break;
    }
  }
  return v;
}

void expect_vec_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
  EXPECT_NEAR(a.z(), b.z(), tol);
}

TEST(WorldObstacles, SphereDistancesByHand) {
  const Obstacle o = compile_obstacle(sphere(Vec3(1, 2, 3), 2));
  SurfacePoint s = obstacle_surface(o, Vec3(1, 2, 8));
  EXPECT_DOUBLE_EQ(s.distance_m, 3);
  expect_vec_near(s.normal, Vec3(0, 0, 1), 1e-15);
  expect_vec_near(s.closest_m, Vec3(1, 2, 5), 1e-15);
  s = obstacle_surface(o, Vec3(1, 2, 3.5));
  EXPECT_DOUBLE_EQ(s.distance_m, -1.5);
  expect_vec_near(s.closest_m, Vec3(1, 2, 5), 1e-15);
  // 3-4-5 off the centre.
  EXPECT_DOUBLE_EQ(obstacle_signed_distance(o, Vec3(4, 6, 3)), 3);
}

TEST(WorldObstacles, BoxWithYawDistancesByHand) {
  // 4 m along its own x, 2 m along its own y, 6 m high; turned 90 deg, so
  // its own x lies along the world's y.
  const Obstacle o = compile_obstacle(box(Vec3(0, 0, 3), Vec3(2, 1, 3), 90));
  // In front of the far face along world y: 5 - 2 (unturned it would be 4).
  SurfacePoint s = obstacle_surface(o, Vec3(0, 5, 3));
  EXPECT_NEAR(s.distance_m, 3, 1e-12);
  expect_vec_near(s.normal, Vec3(0, 1, 0), 1e-12);
  expect_vec_near(s.closest_m, Vec3(0, 2, 3), 1e-12);
  // Beyond a corner: world (3, 4, 7) is local (4, -3, 4), outside by (2, 2, 1).
  s = obstacle_surface(o, Vec3(3, 4, 7));
  EXPECT_NEAR(s.distance_m, 3, 1e-12);
  expect_vec_near(s.closest_m, Vec3(1, 2, 6), 1e-12);
  // Inside, 0.5 m from the face at world x = 1.
  s = obstacle_surface(o, Vec3(0.5, 0, 3));
  EXPECT_NEAR(s.distance_m, -0.5, 1e-12);
  expect_vec_near(s.normal, Vec3(1, 0, 0), 1e-12);
  expect_vec_near(s.closest_m, Vec3(1, 0, 3), 1e-12);
  // 45 deg: a unit cube's corner lies at sqrt(2) along the world x.
  const Obstacle r = compile_obstacle(box(Vec3::Zero(), Vec3(1, 1, 1), 45));
  EXPECT_NEAR(obstacle_signed_distance(r, Vec3(3, 0, 0)), 3 - std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(r.aabb_max_m.x(), std::sqrt(2.0), 1e-12);
}

TEST(WorldObstacles, CylinderDistancesByHand) {
  const Obstacle o = compile_obstacle(cylinder(Vec3(0, 0, 0), 1, 10));
  SurfacePoint s = obstacle_surface(o, Vec3(3, 0, 5));
  EXPECT_DOUBLE_EQ(s.distance_m, 2);
  expect_vec_near(s.normal, Vec3(1, 0, 0), 1e-15);
  s = obstacle_surface(o, Vec3(0, 0, 12));  // above the top, on the axis
  EXPECT_DOUBLE_EQ(s.distance_m, 2);
  expect_vec_near(s.normal, Vec3(0, 0, 1), 1e-15);
  s = obstacle_surface(o, Vec3(0, 4, 14));  // beyond the rim: 3-4-5
  EXPECT_DOUBLE_EQ(s.distance_m, 5);
  expect_vec_near(s.closest_m, Vec3(0, 1, 10), 1e-15);
  s = obstacle_surface(o, Vec3(0, -2, -4));  // below the base rim
  EXPECT_NEAR(s.distance_m, std::sqrt(1.0 + 16.0), 1e-15);
  s = obstacle_surface(o, Vec3(0.5, 0, 5));  // inside, nearer the side
  EXPECT_DOUBLE_EQ(s.distance_m, -0.5);
  expect_vec_near(s.normal, Vec3(1, 0, 0), 1e-15);
  s = obstacle_surface(o, Vec3(0, 0, 9.8));  // inside, nearer the top
  EXPECT_NEAR(s.distance_m, -0.2, 1e-14);
  expect_vec_near(s.closest_m, Vec3(0, 0, 10), 1e-14);
}

// Every random point: the closest point is on the surface at |d| from p, and
// away from edges and the medial axis the normal is the gradient of the
// signed distance (central differences, computed from distances alone).
TEST(WorldObstacles, ClosestPointsAndNormalsAgreeWithTheDistanceField) {
  const std::vector<ObstacleSpec> specs = random_obstacles(30, 7);
  Rng rng(11);
  int gradient_checks = 0;
  for (const ObstacleSpec& spec : specs) {
    const Obstacle o = compile_obstacle(spec);
    const Vec3 mid = 0.5 * (o.aabb_min_m + o.aabb_max_m), half = 0.5 * (o.aabb_max_m - o.aabb_min_m);
    for (int i = 0; i < 400; ++i) {
      const Vec3 p = mid + Vec3(rng.uniform(-2, 2) * half.x(), rng.uniform(-2, 2) * half.y(),
                                rng.uniform(-2, 2) * half.z());
      const SurfacePoint s = obstacle_surface(o, p);
      EXPECT_NEAR((p - s.closest_m).norm(), std::abs(s.distance_m), 1e-9);
      EXPECT_NEAR(obstacle_signed_distance(o, s.closest_m), 0.0, 1e-9);
      EXPECT_NEAR(s.normal.norm(), 1.0, 1e-12);
      const double h = 1e-6;
      Vec3 g;
      for (int a = 0; a < 3; ++a) {
        Vec3 e = Vec3::Zero();
        e[a] = h;
        g[a] = (obstacle_signed_distance(o, p + e) - obstacle_signed_distance(o, p - e)) / (2 * h);
      }
      // Where the field is smooth (|grad| = 1 and both sides agree) the
      // gradient is the normal; kinks (inside, equidistant faces) are skipped.
      if (std::abs(g.norm() - 1.0) < 1e-6 && std::abs(s.distance_m) > 1e-3) {
        expect_vec_near(s.normal, g, 1e-5);
        ++gradient_checks;
      }
    }
  }
  EXPECT_GT(gradient_checks, 8000);  // most of the 12,000 points
}

TEST(WorldObstacles, InvalidSpecsNameTheFieldAndTheRange) {
  EXPECT_EQ(obstacle_spec_error(box(Vec3::Zero(), Vec3(1, 1, 1), 0)), "");
  EXPECT_EQ(obstacle_spec_error(box(Vec3::Zero(), Vec3(1, 0, 1), 0)),
            "half_extents[1]: must be finite and > 0, got 0");
  EXPECT_EQ(obstacle_spec_error(cylinder(Vec3::Zero(), 1, -2)), "height: must be finite and > 0, got -2");
  EXPECT_EQ(obstacle_spec_error(sphere(Vec3(0, std::nan(""), 0), 1)),
            "center: every coordinate must be finite");
  try {
    ObstacleSet set({box(Vec3::Zero(), Vec3(1, 1, 1), 0, "a"), sphere(Vec3::Zero(), -1)}, 10);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "obstacles[1]: radius: must be finite and > 0, got -1");
  }
  EXPECT_THROW(ObstacleSet({box(Vec3::Zero(), Vec3(1, 1, 1), 0, "a"), box(Vec3(5, 0, 0), Vec3(1, 1, 1), 0, "a")}, 10),
               std::invalid_argument);
  ObstacleSet named({box(Vec3::Zero(), Vec3(1, 1, 1), 0, "tower"), sphere(Vec3(9, 0, 0), 1)}, 10);
  EXPECT_EQ(named.name(0), "tower");
  EXPECT_EQ(named.name(1), "obstacle1");
}

// The grid answers exactly what a scan of every obstacle answers, for radii
// below, at and above the index radius, at points inside, near and far.
TEST(WorldObstacles, GridQueriesMatchAScanOfEveryObstacle) {
  const std::vector<ObstacleSpec> specs = random_obstacles(120, 3);
  const double R = 10;
  const ObstacleSet set(specs, R);
  Rng rng(5);
  std::vector<ObstacleHit> hits;
  int nonempty = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 p(rng.uniform(-75, 75), rng.uniform(-75, 75), rng.uniform(-5, 45));
    const double r = i % 4 == 0 ? R : i % 4 == 1 ? 15.0 : rng.uniform(0, R);
    set.nearest(p, r, &hits);
    std::vector<int> want;
    double best = std::numeric_limits<double>::infinity();
    int best_k = -1, first = -1;
    for (int k = 0; k < set.size(); ++k) {
      const double d = obstacle_signed_distance(set[k], p);
      if (d <= r) want.push_back(k);
      if (d < r && first < 0) first = k;
      if (d < best) {
        best = d;
        best_k = k;
      }
    }
    // The avoidance sum over the same hits, in the same order, bit for bit.
    ASSERT_EQ(set.avoidance(p, r, 0.75, 0.5), obstacle_avoidance_term(hits, 0.75, 0.5));
    std::vector<int> got;
    for (const ObstacleHit& h : hits) {
      got.push_back(h.index);
      EXPECT_EQ(h.surface.distance_m, obstacle_signed_distance(set[h.index], p));
    }
    ASSERT_EQ(got, want) << "p = " << p.transpose() << " r = " << r;
    nonempty += !want.empty();
    EXPECT_EQ(set.first_within(p, r), first);
    EXPECT_EQ(set.any_within(p, r), first >= 0);
    int k = -2;
    const double c = set.clearance(p, r, &k);
    if (best < r) {
      EXPECT_EQ(c, best);
      EXPECT_EQ(k, best_k);
    } else {
      EXPECT_EQ(c, r);
      EXPECT_EQ(k, -1);
    }
  }
  EXPECT_GT(nonempty, 3000);  // the test visits real neighbourhoods
}

TEST(WorldObstacles, QueriesOnTheBoundaryAreInclusiveForNearestAndStrictForWithin) {
  const ObstacleSet set({sphere(Vec3::Zero(), 1)}, 10);
  std::vector<ObstacleHit> hits;
  set.nearest(Vec3(11, 0, 0), 10, &hits);  // exactly R from the surface
  EXPECT_EQ(hits.size(), 1u);
  EXPECT_FALSE(set.any_within(Vec3(11, 0, 0), 10));
  EXPECT_TRUE(set.any_within(Vec3(10.999, 0, 0), 10));
  const ObstacleSet none({}, 10);
  EXPECT_EQ(none.clearance(Vec3::Zero(), 5), std::numeric_limits<double>::infinity());
}

// The minimum of the signed distance over a segment, against 20,001 samples:
// never above the samples' minimum, and below it by no more than the
// Lipschitz bound |p1 - p0| / 20,000 / 2.
TEST(WorldObstacles, SegmentApproachMatchesDenseSampling) {
  const std::vector<ObstacleSpec> specs = random_obstacles(30, 21);
  Rng rng(23);
  for (const ObstacleSpec& spec : specs) {
    const Obstacle o = compile_obstacle(spec);
    const Vec3 mid = 0.5 * (o.aabb_min_m + o.aabb_max_m), half = 0.5 * (o.aabb_max_m - o.aabb_min_m);
    for (int i = 0; i < 40; ++i) {
      const Vec3 p0 = mid + Vec3(rng.uniform(-2, 2) * half.x(), rng.uniform(-2, 2) * half.y(),
                                 rng.uniform(-2, 2) * half.z());
      const double len = i % 2 ? rng.uniform(0.01, 1.0) : rng.uniform(1, 30);
      const Vec3 p1 = p0 + len * rng.in_ball(1.0).normalized();
      const SegmentApproach a = obstacle_segment_approach(o, p0, p1);
      const int n = 20000;
      double sampled = std::numeric_limits<double>::infinity();
      for (int j = 0; j <= n; ++j)
        sampled = std::min(sampled, obstacle_signed_distance(o, p0 + (double(j) / n) * (p1 - p0)));
      EXPECT_LE(a.distance_m, sampled + 1e-9);
      EXPECT_GE(a.distance_m, sampled - len / n / 2 - 1e-9);
      EXPECT_GE(a.t, 0.0);
      EXPECT_LE(a.t, 1.0);
      EXPECT_NEAR(obstacle_signed_distance(o, a.point_m), a.distance_m, 1e-12);
    }
  }
}

TEST(WorldObstacles, SegmentClearanceOverTheSetMatchesEachObstacle) {
  const ObstacleSet set(random_obstacles(60, 31), 10);
  Rng rng(37);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p0(rng.uniform(-60, 60), rng.uniform(-60, 60), rng.uniform(0, 40));
    const Vec3 p1 = p0 + rng.in_ball(i % 2 ? 0.5 : 20.0);
    const double max_m = i % 3 ? 5.0 : 50.0;
    int k = -2;
    const SegmentApproach got = set.segment_clearance(p0, p1, max_m, &k);
    double want = max_m;
    int want_k = -1;
    for (int j = 0; j < set.size(); ++j) {
      const double d = obstacle_segment_approach(set[j], p0, p1).distance_m;
      if (d < want) {
        want = d;
        want_k = j;
      }
    }
    EXPECT_EQ(k, want_k);
    EXPECT_EQ(got.distance_m, want);
  }
}

TEST(WorldObstacles, SphereSegmentApproachIsTheClosedForm) {
  const Obstacle o = compile_obstacle(sphere(Vec3(0, 0, 0), 1));
  // The line y = 3 from x = -4 to 4 passes closest at its middle.
  SegmentApproach a = obstacle_segment_approach(o, Vec3(-4, 3, 0), Vec3(4, 3, 0));
  EXPECT_DOUBLE_EQ(a.t, 0.5);
  EXPECT_DOUBLE_EQ(a.distance_m, 2);
  // Moving away: closest at the start.
  a = obstacle_segment_approach(o, Vec3(3, 0, 0), Vec3(6, 0, 0));
  EXPECT_EQ(a.t, 0);
  EXPECT_DOUBLE_EQ(a.distance_m, 2);
  // A box: passing a face edge-on at 2 m, closest along the whole face.
  const Obstacle b = compile_obstacle(box(Vec3::Zero(), Vec3(1, 1, 1), 0));
  a = obstacle_segment_approach(b, Vec3(-5, 3, 0), Vec3(5, 3, 0));
  EXPECT_NEAR(a.distance_m, 2, 1e-9);
  EXPECT_LE(std::abs(a.point_m.x()), 1 + 1e-6);
}

TEST(WorldObstacles, AvoidanceTermByHand) {
  const ObstacleSet set({sphere(Vec3::Zero(), 1), sphere(Vec3(6, 0, 0), 1)}, 10);
  const double r_safe = 0.75, delta = 0.5;
  // 2 m from the first surface: gap 2 - 0.75 = 1.25, dbar^2 = 1.5625 + 0.25.
  // (The second sphere is 2 m away too, on the other side: test it alone.)
  const ObstacleSet one({sphere(Vec3::Zero(), 1)}, 10);
  Vec3 v = one.avoidance(Vec3(3, 0, 0), 10, r_safe, delta);
  expect_vec_near(v, Vec3(1 / 1.8125, 0, 0), 1e-15);
  // Between two equal spheres: the terms cancel.
  v = set.avoidance(Vec3(3, 0, 0), 10, r_safe, delta);
  expect_vec_near(v, Vec3::Zero(), 1e-15);
  // Within r_safe of the surface and inside: the smoothing delta alone.
  v = one.avoidance(Vec3(0, 1.5, 0), 10, r_safe, delta);
  expect_vec_near(v, Vec3(0, 4, 0), 1e-15);
  v = one.avoidance(Vec3(0, 0, 0.5), 10, r_safe, delta);
  expect_vec_near(v, Vec3(0, 0, 4), 1e-15);
  // Beyond R_s of the surface: nothing; exactly at R_s: seen (inclusive).
  v = one.avoidance(Vec3(11.5, 0, 0), 10, r_safe, delta);
  EXPECT_EQ(v, Vec3::Zero());
  v = one.avoidance(Vec3(11, 0, 0), 10, r_safe, delta);
  EXPECT_GT(v.x(), 0);
}

// Closed loop with the paper's sheep caps and tracking law: a sheep pushed
// straight at a wall at its speed cap (v_ref = 3 m/s towards it, plus w_obs
// v_obs) stops short of contact with the default w_obs = 2 m^3/s, and hits
// it with w_obs = 0.5. The minimum distances were computed independently,
// by a 1D loop of the same equations in Python (docs/world.md): 0.828 m and
// a pass through the wall.
TEST(WorldObstacles, DefaultWeightStopsASheepPushedAtAWallAtFullSpeed) {
  const ObstacleSet wall({box(Vec3(0, -20.5, 20), Vec3(50, 0.5, 20), 0)}, 10);  // face at y = -20
  MotionLimits lim;
  lim.v_max_hor_mps = 3.0;
  lim.v_max_up_mps = 2.0;
  lim.v_max_down_mps = 1.5;
  lim.a_max_hor_mps2 = 2.0;
  lim.a_max_up_mps2 = 1.5;
  lim.a_max_down_mps2 = 1.5;
  const double dt = 0.06, r_safe = 0.75, delta = 0.5, R_s = 10;
  const auto min_gap = [&](double w_obs) {
    Vec3 p(0, -5, 20), v = Vec3::Zero();
    double m = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 500; ++k) {
      const Vec3 v_ref = Vec3(0, -3, 0) + w_obs * wall.avoidance(p, R_s, r_safe, delta);
      const Vec3 a = track_velocity(lim, v_ref, v, dt);
      euler_step(&p, &v, a, dt);
      m = std::min(m, wall.clearance(p, 100));
    }
    return m;
  };
  EXPECT_NEAR(min_gap(2.0), 0.828, 1e-3);
  EXPECT_GT(min_gap(2.0), 0.25);  // r_indiv: no contact
  EXPECT_LT(min_gap(0.5), 0.25);  // contact
}

}  // namespace
}  // namespace skyherd
