// The six critics of J (paper eq. (cost), section 4.2; the formulas of
// /work/shared/notes/navigator.md) on hand-built rollouts at their edge
// values; every expected value is worked out by hand in the comments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "controllers/dwa/critics.hpp"
#include "scenarios/scenario_io.hpp"

namespace skyherd {
namespace {

const std::string kPaper = std::string(SKYHERD_SOURCE_DIR) + "/scenarios/paper_dispersed.yaml";

// A rollout of H steps in which every sheep and the navigator stay where
// they are given; the distance and altitude records are filled from them
// unless a test overwrites them.
Rollout static_rollout(int H, const Vec3& nav, const std::vector<Vec3>& sheep,
                       const std::vector<Vec3>& sheep_v_end = {}) {
  Rollout r;
  r.n_sheep = static_cast<int>(sheep.size());
  r.n_steps = H;
  r.nav_p_m.assign(H + 1, nav);
  r.nav_a_mps2.assign(H, Vec3::Zero());
  for (int j = 0; j <= H; ++j)
    for (const Vec3& p : sheep) r.sheep_p_m.push_back(p);
  r.sheep_v_end_mps = sheep_v_end.empty() ? std::vector<Vec3>(sheep.size(), Vec3::Zero()) : sheep_v_end;
  double dmin = INFINITY, low = nav.z();
  for (const Vec3& p : sheep) {
    dmin = std::min(dmin, (p - nav).norm());
    low = std::min(low, p.z());
  }
  r.nav_sheep_min_m.assign(H + 1, dmin);
  r.min_altitude_m.assign(H + 1, low);
  r.min_sheep_pair_m = INFINITY;
  return r;
}

// The paper scenario's context values: R_d 60, r_safe 0.75, sheep cap 3,
// navigator cap 6, horizon 2 s.
PlanContext context(std::vector<int> target, const Vec3& goal, double d0 = 0) {
  PlanContext c;
  c.mode = TargetMode::Guidance;
  c.target = std::move(target);
  c.goal_m = goal;
  c.horizon_s = 2.0;
  c.sensing_radius_m = 60;
  c.r_safe_m = 0.75;
  c.sheep_v_max_hor_mps = 3.0;
  c.nav_v_max_hor_mps = 6.0;
  c.d0_m = d0;
  return c;
}

// ------------------------------------------------------------- velocity

VelocityCritic velocity_critic() {
  VelocityCriticParams p;
  p.weight = 1;
  p.phi_max_deg = 60;  // cos phi_max = 0.5
  p.d_eta_m = 20;
  return VelocityCritic(p);
}

// One target sheep at the origin, goal 100 m along -y (u = (0, -1, 0)),
// moving at velocity v at the end of the horizon.
double velocity_score(const Vec3& v, const Vec3& goal = Vec3(0, -100, 0)) {
  const Rollout r = static_rollout(10, Vec3(0, 50, 0), {Vec3::Zero()}, {v});
  return velocity_critic().score(context({0}, goal), r);
}

Vec3 at_angle_from_goal_dir(double deg, double speed) {
  // Rotated from u = (0, -1, 0) by deg in the horizontal plane.
  const double a = deg * M_PI / 180;
  return speed * Vec3(std::sin(a), -std::cos(a), 0);
}

TEST(DwaVelocityCritic, StraightAtTheGoalAtTheSheepCapFarAwayIsMinusOne) {
  // gamma = 1 (cos phi = 1), v_scale = 3 / 3 = 1, eta = min(1, 100 / 20) = 1.
  EXPECT_DOUBLE_EQ(velocity_score(Vec3(0, -3, 0)), -1.0);
  // Faster than the cap still counts as 1 (v_scale clamped).
  EXPECT_DOUBLE_EQ(velocity_score(Vec3(0, -5, 0)), -1.0);
  // Half the cap: v_scale = 0.5.
  EXPECT_DOUBLE_EQ(velocity_score(Vec3(0, -1.5, 0)), -0.5);
}

TEST(DwaVelocityCritic, MovingAwayOrStillIsZero) {
  EXPECT_EQ(velocity_score(Vec3(0, 3, 0)), 0.0);
  EXPECT_EQ(velocity_score(Vec3(0, 0, 0)), 0.0);
  // Perpendicular: cos phi = 0 < 0.5.
  EXPECT_EQ(velocity_score(Vec3(3, 0, 0)), 0.0);
}

TEST(DwaVelocityCritic, DeviationAtOrBeyondPhiMaxIsZero) {
  EXPECT_EQ(velocity_score(at_angle_from_goal_dir(70, 3)), 0.0);
  EXPECT_EQ(velocity_score(at_angle_from_goal_dir(-61, 3)), 0.0);
  // At exactly phi_max gamma = (cos 60 - cos 60) / (1 - cos 60) = 0
  // (up to the rounding of cos and the vector).
  EXPECT_NEAR(velocity_score(at_angle_from_goal_dir(60, 3)), 0.0, 1e-12);
  // Just inside: small but negative.
  EXPECT_LT(velocity_score(at_angle_from_goal_dir(55, 3)), 0.0);
}

TEST(DwaVelocityCritic, HalfwayInCosineHalvesGamma) {
  // cos phi = (1 + 0.5) / 2 = 0.75 -> gamma = (0.75 - 0.5) / 0.5 = 0.5.
  const double deg = std::acos(0.75) * 180 / M_PI;
  // Speed 4: v_scale = min(1, 4 * 0.75 / 3) = 1 -> score = -0.5.
  EXPECT_NEAR(velocity_score(at_angle_from_goal_dir(deg, 4)), -0.5, 1e-12);
  // Speed 3: v_scale = 3 * 0.75 / 3 = 0.75 -> score = -0.5 * 0.75 = -0.375.
  EXPECT_NEAR(velocity_score(at_angle_from_goal_dir(deg, 3)), -0.375, 1e-12);
}

TEST(DwaVelocityCritic, FadesNearTheGoal) {
  // Goal d_eta / 2 = 10 m away: eta = 0.5, so straight at the cap gives -0.5.
  EXPECT_DOUBLE_EQ(velocity_score(Vec3(0, -3, 0), Vec3(0, -10, 0)), -0.5);
  // d_eta away: eta = 1.
  EXPECT_DOUBLE_EQ(velocity_score(Vec3(0, -3, 0), Vec3(0, -20, 0)), -1.0);
}

TEST(DwaVelocityCritic, UsesTheTargetMeanVelocityAtTheEnd) {
  // Two target members moving (0,-3,0) and (0,-1,0): mean (0,-2,0) ->
  // v_scale 2/3; a third sheep outside the target racing to the goal is
  // ignored. Centroid of the target (0, 0, 0), goal 100 m along -y.
  const Rollout r = static_rollout(5, Vec3(0, 50, 0), {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 5, 0)},
                                   {Vec3(0, -3, 0), Vec3(0, -1, 0), Vec3(0, -30, 0)});
  EXPECT_NEAR(velocity_critic().score(context({0, 1}, Vec3(0, -100, 0)), r), -2.0 / 3.0, 1e-12);
}

// ------------------------------------------------------------- position

PositionCriticParams position_params() {
  PositionCriticParams p;
  p.weight = 1;
  p.d_near_m = 10;
  p.d_far_m = 25;
  p.standoff_m = 6;
  p.sigma_m = 4;
  p.kappa = 2;
  return p;
}

TEST(DwaPositionCritic, GFarIsASmoothStepFromDNearToDFar) {
  const PositionCritic c(position_params());
  EXPECT_EQ(c.g_far(10), 0.0);
  EXPECT_EQ(c.g_far(3), 0.0);
  EXPECT_EQ(c.g_far(25), 1.0);
  EXPECT_EQ(c.g_far(80), 1.0);
  // Midpoint 17.5: x = 0.5 -> 3 x^2 - 2 x^3 = 0.75 - 0.25 = 0.5.
  EXPECT_DOUBLE_EQ(c.g_far(17.5), 0.5);
  // Quarter 13.75: x = 0.25 -> 0.1875 - 0.03125 = 0.15625.
  EXPECT_DOUBLE_EQ(c.g_far(13.75), 0.15625);
}

TEST(DwaPositionCritic, AlignIsOneExactlyBehindAtTheStandoffAndZeroInFront) {
  // One target sheep at (0, 0, 30), goal along -y: "behind" is +y.
  const PositionCritic c(position_params());
  const Vec3 s(0, 0, 30), goal(0, -100, 30);
  const PlanContext ctx = context({0}, goal, 6);
  // Behind at the standoff: ((1 + 1) / 2)^2 * exp(0) = 1.
  const Rollout behind = static_rollout(10, s + Vec3(0, 6, 0), {s});
  EXPECT_DOUBLE_EQ(c.r_align(ctx, behind), 1.0);
  // d0 = 6 < d_near: g_far = 0, so c_pos = -R_align = -1.
  EXPECT_DOUBLE_EQ(c.score(ctx, behind), -1.0);
  // In front at the standoff: behind = -1 -> (0 / 2)^2 = 0.
  const Rollout front = static_rollout(10, s - Vec3(0, 6, 0), {s});
  EXPECT_EQ(c.r_align(ctx, front), 0.0);
  // Beside at the standoff: behind = 0 -> (1/2)^2 = 0.25.
  const Rollout side = static_rollout(10, s + Vec3(6, 0, 0), {s});
  EXPECT_NEAR(c.r_align(ctx, side), 0.25, 1e-15);
  // Behind but 4 m too far: exp(-(4 / 4)^2) = e^-1.
  const Rollout far = static_rollout(10, s + Vec3(0, 10, 0), {s});
  EXPECT_NEAR(c.r_align(ctx, far), std::exp(-1.0), 1e-15);
}

TEST(DwaPositionCritic, AlignStandoffIsToTheNearestMember) {
  // The code's stated choice (position_critic.cpp: "the standoff is measured
  // to the nearest member"): members at (0,0) and (0,-2) along the goal axis,
  // centroid (0,-1); the navigator at (0,6) is 6 m from the nearest member
  // and straight behind the centroid: R_align = 1.
  const PositionCritic c(position_params());
  const Rollout r = static_rollout(10, Vec3(0, 6, 30), {Vec3(0, 0, 30), Vec3(0, -2, 30)});
  EXPECT_DOUBLE_EQ(c.r_align(context({0, 1}, Vec3(0, -100, 30), 6), r), 1.0);
}

// The navigator moves from p0 to pT in a straight line; the sheep stay.
Rollout moving_nav(int H, const Vec3& p0, const Vec3& pT, const std::vector<Vec3>& sheep) {
  Rollout r = static_rollout(H, p0, sheep);
  for (int j = 0; j <= H; ++j) r.nav_p_m[j] = p0 + (pT - p0) * (static_cast<double>(j) / H);
  return r;
}

TEST(DwaPositionCritic, ProgressIsClosingOnTheDrivingPointOverVmaxT) {
  // One sheep at the origin, goal along -y: the driving point is
  // q = c - (radius 0 + standoff 6) u = (0, 6, 0). v_max T = 6 * 2 = 12.
  const PositionCritic c(position_params());
  const Vec3 q(0, 6, 0);
  const PlanContext ctx = context({0}, Vec3(0, -100, 0), 30);
  // 20 m -> 8 m from q: closed 12 = v_max T -> +1.
  const Rollout best = moving_nav(33, q + Vec3(0, 20, 0), q + Vec3(0, 8, 0), {Vec3::Zero()});
  EXPECT_NEAR(c.r_prog(ctx, best), 1.0, 1e-12);
  // d0 = 30 > d_far: g_far = 1 -> c_pos = -R_prog = -1.
  EXPECT_NEAR(c.score(ctx, best), -1.0, 1e-12);
  // Closing 6: +0.5.
  const Rollout half = moving_nav(33, q + Vec3(20, 0, 0), q + Vec3(14, 0, 0), {Vec3::Zero()});
  EXPECT_NEAR(c.r_prog(ctx, half), 0.5, 1e-12);
  // Receding 30 m: -2.5, clamped to -1.
  const Rollout away = moving_nav(33, q + Vec3(0, 20, 0), q + Vec3(0, 50, 0), {Vec3::Zero()});
  EXPECT_EQ(c.r_prog(ctx, away), -1.0);
  EXPECT_EQ(c.score(ctx, away), 1.0);
}

TEST(DwaPositionCritic, DrivingPointIsBeyondTheClusterEdge) {
  // Members at (-2,0) and (2,0): centroid (0,0), radius 2, so q = (0, 8, 0).
  // The navigator goes sideways from (12, 8) (12 from q) to q itself:
  // closed 12 -> +1. (Were q at the bare standoff (0, 6), it would close
  // sqrt(148) - 2 = 10.17 only.)
  const PositionCritic c(position_params());
  const Rollout r = moving_nav(33, Vec3(12, 8, 0), Vec3(0, 8, 0), {Vec3(-2, 0, 0), Vec3(2, 0, 0)});
  EXPECT_NEAR(c.r_prog(context({0, 1}, Vec3(0, -100, 0), 30), r), 1.0, 1e-12);
}

TEST(DwaPositionCritic, BlendsTheRegimesByGFar) {
  // d0 = 17.5 -> g_far = 0.5. The navigator goes from (0,16) to exactly
  // behind at the standoff (0,6): R_align = 1; closed on q = (0,6): 10 / 12.
  // c_pos = -(0.5 * 1 + 0.5 * 10/12).
  const PositionCritic c(position_params());
  const Rollout r = moving_nav(33, Vec3(0, 16, 0), Vec3(0, 6, 0), {Vec3::Zero()});
  EXPECT_NEAR(c.score(context({0}, Vec3(0, -100, 0), 17.5), r), -(0.5 + 0.5 * 10.0 / 12.0), 1e-12);
}

// ---------------------------------------------------------- observation

TEST(DwaObservationCritic, ZeroInsideTheThresholdViolationCostBeyond) {
  ObservationCriticParams p;
  p.weight = 1;
  p.beta_m = 10;  // threshold R_d - beta = 60 - 10 = 50
  const ObservationCritic c(p);
  const PlanContext ctx = context({0}, Vec3(0, -100, 0));
  Rollout r = static_rollout(10, Vec3::Zero(), {Vec3(0, 45, 0)});
  EXPECT_EQ(c.score(ctx, r), 0.0);
  r.nav_sheep_min_m.back() = 50;
  EXPECT_EQ(c.score(ctx, r), 0.0);
  // delta = 2.5 -> 2.5 * 3.5 = 8.75.
  r.nav_sheep_min_m.back() = 52.5;
  EXPECT_DOUBLE_EQ(c.score(ctx, r), 8.75);
  // delta = 0.5 -> 0.75.
  r.nav_sheep_min_m.back() = 50.5;
  EXPECT_DOUBLE_EQ(c.score(ctx, r), 0.75);
  // Terminal: only the end of the horizon counts.
  r.nav_sheep_min_m.assign(11, 100.0);
  r.nav_sheep_min_m.back() = 40;
  EXPECT_EQ(c.score(ctx, r), 0.0);
}

// ---------------------------------------------------------------- split

SplitCritic split_critic() {
  SplitCriticParams p;
  p.weight = 1;
  p.sigma_w_m = 5;
  p.kappa_b = 2;
  p.d_xi_m = 10;
  return SplitCritic(p);
}

TEST(DwaSplitCritic, InFrontOfASheepIsWTimesBTimesXi) {
  // Sheep at the origin, goal 100 m along -y; the navigator 3 m straight in
  // front: w = exp(-(3/5)^2) = exp(-0.36), b = 1^2, xi = min(1, 100/10) = 1,
  // at every step -> mean exp(-0.36).
  const SplitCritic c = split_critic();
  const PlanContext ctx = context({0}, Vec3(0, -100, 0));
  EXPECT_NEAR(c.score(ctx, static_rollout(20, Vec3(0, -3, 0), {Vec3::Zero()})), std::exp(-0.36), 1e-14);
  // 45 deg off the goal direction: cos^2 = 0.5.
  const Vec3 diag = 3.0 * Vec3(std::sqrt(0.5), -std::sqrt(0.5), 0);
  EXPECT_NEAR(c.score(ctx, static_rollout(20, diag, {Vec3::Zero()})), 0.5 * std::exp(-0.36), 1e-12);
  // Sheep 5 m from its goal, the navigator 3 m in front: xi = 0.5.
  EXPECT_NEAR(c.score(context({0}, Vec3(0, -5, 0)), static_rollout(20, Vec3(0, -3, 0), {Vec3::Zero()})),
              0.5 * std::exp(-0.36), 1e-14);
}

TEST(DwaSplitCritic, BehindOrBesideASheepIsZero) {
  const SplitCritic c = split_critic();
  const PlanContext ctx = context({0}, Vec3(0, -100, 0));
  EXPECT_EQ(c.score(ctx, static_rollout(20, Vec3(0, 3, 0), {Vec3::Zero()})), 0.0);
  EXPECT_NEAR(c.score(ctx, static_rollout(20, Vec3(3, 0, 0), {Vec3::Zero()})), 0.0, 1e-30);
}

TEST(DwaSplitCritic, SheepAtTheGoalNoLongerCounts) {
  // xi = min(1, 0 / d_xi) = 0.
  const SplitCritic c = split_critic();
  EXPECT_EQ(c.score(context({0}, Vec3::Zero()), static_rollout(20, Vec3(0, -3, 0), {Vec3::Zero()})), 0.0);
}

TEST(DwaSplitCritic, AveragesOverMembersAndPredictedSteps) {
  // Two members at (0,0) and (0,6), goal along -y, the navigator at (0,3):
  // in front of the second (b = 1, w = exp(-0.36)) and behind the first
  // (b = 0): the member mean is exp(-0.36) / 2.
  const SplitCritic c = split_critic();
  const PlanContext ctx = context({0, 1}, Vec3(0, -100, 0));
  Rollout r = static_rollout(20, Vec3(0, 3, 0), {Vec3::Zero(), Vec3(0, 6, 0)});
  EXPECT_NEAR(c.score(ctx, r), 0.5 * std::exp(-0.36), 1e-14);
  // The navigator there for steps 1..5 of 20 only and far away otherwise
  // (100 m: w = exp(-400) ~ 0) -> 5/20 of it.
  for (int j = 0; j <= 20; ++j)
    if (j == 0 || j > 5) r.nav_p_m[j] = Vec3(0, -100, 0);
  EXPECT_NEAR(c.score(ctx, r), 0.25 * 0.5 * std::exp(-0.36), 1e-14);
}

// ------------------------------------------------- clearance and altitude

TEST(DwaClearanceCritic, ZeroWhenClearWorstStepWhenNot) {
  const ClearanceCritic c(ClearanceCriticParams{1.0});
  const PlanContext ctx = context({0}, Vec3(0, -100, 0));  // r_safe 0.75 -> 2 r_safe = 1.5
  Rollout r = static_rollout(10, Vec3::Zero(), {Vec3(0, 3, 0)});
  EXPECT_EQ(c.score(ctx, r), 0.0);
  r.nav_sheep_min_m[5] = 1.5;  // exactly at 2 r_safe
  EXPECT_EQ(c.score(ctx, r), 0.0);
  // Step 3 at 1.0 (delta 0.5 -> 0.75), step 7 at 1.2 (delta 0.3 -> 0.39):
  // the maximum, 0.75, not the sum 1.14.
  r.nav_sheep_min_m[3] = 1.0;
  r.nav_sheep_min_m[7] = 1.2;
  EXPECT_DOUBLE_EQ(c.score(ctx, r), 0.75);
  // The last step counts too: 0.5 -> delta 1 -> 2.
  r.nav_sheep_min_m[10] = 0.5;
  EXPECT_DOUBLE_EQ(c.score(ctx, r), 2.0);
}

TEST(DwaAltitudeCritic, ZeroWhenClearWorstStepWhenNot) {
  AltitudeCriticParams p;
  p.weight = 1;
  p.z_min_m = 5;
  const AltitudeCritic c(p);
  const PlanContext ctx = context({0}, Vec3(0, -100, 0));
  Rollout r = static_rollout(10, Vec3(0, 0, 30), {Vec3(0, 3, 10)});
  EXPECT_EQ(c.score(ctx, r), 0.0);
  // Step 2 at 4 m (delta 1 -> 2), step 8 at 3 m (delta 2 -> 6): max 6, not 8.
  r.min_altitude_m[2] = 4;
  r.min_altitude_m[8] = 3;
  EXPECT_DOUBLE_EQ(c.score(ctx, r), 6.0);
  // At z_min exactly: nothing.
  r.min_altitude_m.assign(11, 5.0);
  EXPECT_EQ(c.score(ctx, r), 0.0);
}

// ----------------------------------------------------------- the list

TEST(DwaCritics, MakeCriticsGivesTheSixInThePaperOrderWithTheScenarioWeights) {
  const Scenario s = load_scenario(kPaper, {"navigator.type=dwa", "navigator.critics.velocity.weight=1.5",
                                            "navigator.critics.position.weight=2.5",
                                            "navigator.critics.observation.weight=0.25",
                                            "navigator.critics.split.weight=3",
                                            "navigator.critics.clearance.weight=4",
                                            "navigator.critics.altitude.weight=0"});
  const auto critics = make_critics(s.navigator.dwa.critics);
  ASSERT_EQ(critics.size(), 6u);
  const char* names[] = {"velocity", "position", "observation", "split", "clearance", "altitude"};
  const double weights[] = {1.5, 2.5, 0.25, 3, 4, 0};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(critics[i]->name(), names[i]);
    EXPECT_EQ(critics[i]->weight(), weights[i]) << names[i];
  }
  // The shape parameters reach the critics too: the scenario's d_eta = 20,
  // so a target 10 m from its goal heading straight in at the cap scores -0.5.
  const Rollout r = static_rollout(5, Vec3(0, 50, 0), {Vec3::Zero()}, {Vec3(0, -3, 0)});
  EXPECT_DOUBLE_EQ(critics[0]->score(context({0}, Vec3(0, -10, 0)), r), -0.5);
}

}  // namespace
}  // namespace skyherd
