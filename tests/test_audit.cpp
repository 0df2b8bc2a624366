// Tests of audit/ (and engine/contact_query): planted contacts at and between
// samples, a ground touch, caps from columns and finite differences, clean
// trajectories, every kind of bad CSV with its line, a brute-force
// cross-check on random trajectories, and agreement with `skyherd run`.
#include <gtest/gtest.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>
#include <vector>

#include "apps/audit_command.hpp"
#include "apps/runner.hpp"
#include "audit/audit_file.hpp"
#include "audit/auditor.hpp"
#include "audit/trajectory_reader.hpp"
#include "core/errors.hpp"
#include "core/number_format.hpp"
#include "core/rng.hpp"
#include "engine/contact_query.hpp"
#include "scenarios/scenario_io.hpp"

namespace fs = std::filesystem;

#include "tests/test_support.hpp"

namespace skyherd {
namespace {

constexpr double kRi = 0.25;
constexpr double kRs = 0.75;

AuditConfig config(double ri = kRi, double rs = kRs) {
  AuditConfig c;
  c.r_indiv_m = ri;
  c.r_safe_m = rs;
  return c;
}

struct Traj {
  std::vector<double> t;
  std::vector<std::vector<Vec3>> p;  // [sample][agent]
  std::vector<std::vector<Vec3>> v, a;  // empty: not given
  std::vector<Role> roles;            // per agent (id = index)
};

std::vector<AgentSample> sample_of(const Traj& tr, std::size_t k) {
  std::vector<AgentSample> s(tr.p[k].size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    s[i].id = static_cast<int>(i);
    s[i].role = tr.roles.empty() ? Role::Sheep : tr.roles[i];
    s[i].p_m = tr.p[k][i];
    if (!tr.v.empty()) s[i].v_mps = tr.v[k][i];
    if (!tr.a.empty()) s[i].a_mps2 = tr.a[k][i];
  }
  return s;
}

AuditReport audit(const Traj& tr, const AuditConfig& c) {
  Auditor au(c);
  for (std::size_t k = 0; k < tr.t.size(); ++k) au.add_sample(tr.t[k], sample_of(tr, k));
  return au.finish();
}

// Two agents far apart at 10 m altitude and sample times 0, 1, 2.
Traj two_agents(const std::vector<Vec3>& p0, const std::vector<Vec3>& p1) {
  Traj tr;
  tr.t = {0, 1, 2};
  tr.p = {p0, p1, p0};
  return tr;
}

fs::path scratch(const std::string& name) { return test::scratch_path("audit", name); }
using test::read_text;


fs::path write_text(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string csv_of(const Traj& tr, bool with_role) {
  std::string s = with_role ? "t,agent,role,x,y,z" : "t,agent,x,y,z";
  if (!tr.v.empty()) s += ",vx,vy,vz";
  if (!tr.a.empty()) s += ",ax,ay,az";
  s += "\n";
  for (std::size_t k = 0; k < tr.t.size(); ++k)
    for (std::size_t i = 0; i < tr.p[k].size(); ++i) {
      s += format_number(tr.t[k]) + "," + std::to_string(i);
      if (with_role) s += std::string(",") + role_name(tr.roles.empty() ? Role::Sheep : tr.roles[i]);
      std::vector<const Vec3*> xs = {&tr.p[k][i]};
      if (!tr.v.empty()) xs.push_back(&tr.v[k][i]);
      if (!tr.a.empty()) xs.push_back(&tr.a[k][i]);
      for (const Vec3* x : xs)
        for (int c = 0; c < 3; ++c) s += "," + format_number((*x)[c]);
      s += "\n";
    }
  return s;
}

AuditPlan plan_for(const AuditConfig& c, std::optional<int> nav = {}) {
  AuditPlan p;
  p.config = c;
  p.read.navigator_id = nav;
  return p;
}

// A report as JSON without the input name, for comparisons.
std::string json_without_input(AuditReport r) {
  r.input.clear();
  return audit_json(r);
}

// ------------------------------------------------------------ ContactQuery

TEST(ContactQuery, EqualsBruteForceOnRandomConfigurations) {
  Rng rng(7);
  const double r = 0.4;
  ContactQuery q(r, 300);
  for (int rep = 0; rep < 5; ++rep) {
    std::vector<Vec3> p(300);
    for (Vec3& x : p) x = Vec3(rng.uniform(0, 12), rng.uniform(0, 12), rng.uniform(-0.5, 8));
    const std::vector<Contact>& got = q.detect(p);
    std::vector<std::tuple<int, int, double>> want;
    for (int i = 0; i < 300; ++i) {
      if (p[i].z() < r) want.emplace_back(i, kGround, r - p[i].z());
      for (int j = i + 1; j < 300; ++j) {
        const double d = (p[i] - p[j]).norm();
        if (d < 2 * r) want.emplace_back(i, j, 2 * r - d);
      }
    }
    std::sort(want.begin(), want.end());
    ASSERT_EQ(got.size(), want.size()) << "rep " << rep;
    ASSERT_GT(want.size(), 50u);
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_EQ(got[k].a, std::get<0>(want[k]));
      EXPECT_EQ(got[k].b, std::get<1>(want[k]));
      EXPECT_NEAR(got[k].depth_m, std::get<2>(want[k]), 1e-12);
    }
  }
}

TEST(ContactQuery, RejectsBadInput) {
  EXPECT_THROW(ContactQuery(0, 3), std::invalid_argument);
  EXPECT_THROW(ContactQuery(0.5, -1), std::invalid_argument);
  ContactQuery q(0.5, 2);
  EXPECT_THROW(q.detect({Vec3(0, 0, 5)}), std::invalid_argument);
  EXPECT_THROW(q.detect({Vec3(0, 0, 5), Vec3(0, NAN, 5)}), std::invalid_argument);
}

// ------------------------------------------------------------ planted cases

TEST(Audit, ContactAtASampleTime) {
  // Agents 0 and 1 are 0.4 m apart at t = 1 only (2 r_indiv = 0.5 m); agent
  // 2 stays far away.
  Traj tr = two_agents({{0, 0, 10}, {5, 0, 10}, {50, 0, 10}}, {{0, 0, 10}, {0.4, 0, 10}, {50, 0, 10}});
  const AuditReport r = audit(tr, config());
  EXPECT_EQ(r.contacts.count, 1);
  EXPECT_EQ(r.contacts.events, 1);
  EXPECT_EQ(r.contacts.events_by_pair[static_cast<int>(PairKind::SheepSheep)], 1);
  EXPECT_EQ(r.contacts_between.count, 0);
  EXPECT_NEAR(r.contacts.worst.depth_m, 0.1, 1e-12);
  EXPECT_EQ(r.contacts.worst.t_s, 1);
  EXPECT_EQ(r.contacts.worst.a, 0);
  EXPECT_EQ(r.contacts.worst.b, 1);
  ASSERT_TRUE(r.first_contact);
  EXPECT_EQ(r.first_contact->t_start_s, 1);
  EXPECT_EQ(r.first_contact->kind, EventKind::Contact);
  EXPECT_FALSE(r.clean());
  // Events: the contact at t = 1, and on the way in and out the pair passes
  // below 2 r_safe only at the sample t = 1 (straight lines end there).
  ASSERT_EQ(r.events.size(), 1u);
  const AuditEvent& e = r.events[0];
  EXPECT_EQ(e.kind, EventKind::Contact);
  EXPECT_EQ(e.t_start_s, 1);
  EXPECT_EQ(e.t_end_s, 1);
  EXPECT_EQ(e.samples, 1);
  EXPECT_NEAR(e.min_distance_m, 0.4, 1e-12);
  EXPECT_NEAR(e.max_depth_m, 0.1, 1e-12);
  ASSERT_EQ(r.closest_pairs.size(), 1u);
  EXPECT_NEAR(r.closest_pairs[0].min_distance_m, 0.4, 1e-12);
  EXPECT_NEAR(r.min_sheep_sheep_m, 0.4, 1e-12);
}

TEST(Audit, DronesPassingThroughEachOtherBetweenCleanSamples) {
  // Head-on at 10 m/s, sampled at t = 0, 1, 2: 10 m apart at every sample,
  // through each other at t = 0.5 and 1.5.
  Traj tr;
  tr.t = {0, 1, 2};
  tr.p = {{{-5, 0, 10}, {5, 0, 10}}, {{5, 0, 10}, {-5, 0, 10}}, {{-5, 0, 10}, {5, 0, 10}}};
  const AuditReport r = audit(tr, config());
  EXPECT_EQ(r.contacts.count, 0);
  EXPECT_EQ(r.near_misses.count, 0);
  EXPECT_EQ(r.contacts_between.count, 2);
  EXPECT_EQ(r.contacts_between.events, 2);
  EXPECT_EQ(r.near_misses_between.count, 0);  // a contact is not also a near miss
  EXPECT_NEAR(r.contacts_between.worst.value, 0, 1e-12);
  EXPECT_NEAR(r.contacts_between.worst.depth_m, 0.5, 1e-12);
  EXPECT_EQ(r.contacts_between.worst.t_s, 0.5);
  EXPECT_EQ(r.contacts_between.worst.interval_start_s, 0);
  EXPECT_EQ(r.contacts_between.worst.interval_end_s, 1);
  ASSERT_TRUE(r.first_contact);
  EXPECT_EQ(r.first_contact->kind, EventKind::ContactBetweenSamples);
  // |10 - 20 s| < 0.5 from s = 0.475 to 0.525.
  EXPECT_NEAR(r.first_contact->t_start_s, 0.475, 1e-12);
  EXPECT_NEAR(r.first_contact->t_end_s, 0.525, 1e-12);
  ASSERT_EQ(r.closest_pairs.size(), 1u);
  EXPECT_NEAR(r.closest_pairs[0].min_distance_m, 0, 1e-12);
  EXPECT_FALSE(r.clean());
}

TEST(Audit, NearMissBetweenSamplesOnly) {
  // Passing 1.0 m apart (between 2 r_indiv = 0.5 and 2 r_safe = 1.5).
  Traj tr;
  tr.t = {0, 1};
  tr.p = {{{-5, 0, 10}, {5, 1, 10}}, {{5, 0, 10}, {-5, 1, 10}}};
  const AuditReport r = audit(tr, config());
  EXPECT_EQ(r.contacts.count + r.contacts_between.count + r.near_misses.count, 0);
  EXPECT_EQ(r.near_misses_between.count, 1);
  EXPECT_NEAR(r.near_misses_between.worst.value, 1.0, 1e-12);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, EventKind::NearMissBetweenSamples);
  EXPECT_NEAR(r.events[0].t_min_s, 0.5, 1e-12);
  // |(10 - 20 s, 1)| < 1.5 while |10 - 20 s| < sqrt(1.25).
  EXPECT_NEAR(r.events[0].t_start_s, 0.5 - std::sqrt(1.25) / 20, 1e-12);
  EXPECT_NEAR(r.events[0].t_end_s, 0.5 + std::sqrt(1.25) / 20, 1e-12);
}

TEST(Audit, NearMissEventOverConsecutiveSamples) {
  Traj tr;
  tr.t = {0, 1, 2, 3, 4};
  const double d[5] = {5, 1.2, 1.0, 1.3, 5};  // below 1.5 at t = 1, 2, 3
  for (double x : d) tr.p.push_back({{0, 0, 10}, {x, 0, 10}});
  const AuditReport r = audit(tr, config());
  EXPECT_EQ(r.near_misses.count, 3);
  EXPECT_EQ(r.near_misses.events, 1);
  EXPECT_EQ(r.near_misses_between.count, 0);
  ASSERT_EQ(r.events.size(), 1u);
  const AuditEvent& e = r.events[0];
  EXPECT_EQ(e.kind, EventKind::NearMiss);
  EXPECT_EQ(e.t_start_s, 1);
  EXPECT_EQ(e.t_end_s, 3);
  EXPECT_EQ(e.samples, 3);
  EXPECT_EQ(e.min_distance_m, 1.0);
  EXPECT_EQ(e.t_min_s, 2);
  EXPECT_FALSE(e.open_at_end);
}

TEST(Audit, GroundTouchAndAltitudeFloor) {
  Traj tr;
  tr.t = {0, 1, 2};
  tr.p = {{{0, 0, 5}}, {{0, 0, 0.2}}, {{0, 0, 0.2}}};
  AuditConfig c = config();
  c.altitude_floor_m = 1;
  const AuditReport r = audit(tr, c);
  EXPECT_EQ(r.contacts.count, 2);
  EXPECT_EQ(r.contacts.events, 1);
  EXPECT_EQ(r.contacts.events_by_pair[static_cast<int>(PairKind::Ground)], 1);
  EXPECT_EQ(r.contacts.worst.b, kGround);
  EXPECT_NEAR(r.contacts.worst.depth_m, 0.05, 1e-12);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].pair, PairKind::Ground);
  EXPECT_EQ(r.events[0].t_start_s, 1);
  EXPECT_EQ(r.events[0].t_end_s, 2);
  EXPECT_TRUE(r.events[0].open_at_end);
  EXPECT_EQ(r.altitude.count, 2);
  EXPECT_EQ(r.altitude.worst.value, 0.2);
  EXPECT_EQ(r.min_altitude_m, 0.2);
  ASSERT_TRUE(r.first_contact);
  EXPECT_EQ(r.first_contact->pair, PairKind::Ground);
}

TEST(Audit, SpeedAndAccelerationOverTheCapsFromColumns) {
  Traj tr;
  tr.t = {0, 1};
  tr.roles = {Role::Sheep, Role::Navigator};
  tr.p = {{{0, 0, 10}, {20, 0, 10}}, {{0, 0, 10}, {20, 0, 10}}};
  // Sheep: 3.5 m/s horizontal (cap 3) at t = 0; a_z = 2 (cap up 1.5) at t = 1.
  // Navigator: 5.9 m/s (cap 6) and a_z = -1.9 (cap down 2): fine.
  tr.v = {{{3.5, 0, 0}, {5.9, 0, 0}}, {{0, 0, 0}, {0, 0, 0}}};
  tr.a = {{{0, 0, 0}, {0, 0, -1.9}}, {{0, 0, 2}, {0, 0, 0}}};
  AuditConfig c = config();
  c.sheep_limits = {3, 2, 1.5, 2, 1.5, 1.5};
  c.navigator_limits = {6, 3, 2, 3, 2, 2};
  const AuditReport r = audit(tr, c);
  EXPECT_EQ(r.speed.count, 1);
  EXPECT_EQ(r.speed.worst.a, 0);
  EXPECT_EQ(r.speed.worst.t_s, 0);
  EXPECT_EQ(r.speed.worst.component, "horizontal");
  EXPECT_EQ(r.speed.worst.value, 3.5);
  EXPECT_EQ(r.speed.worst.limit, 3);
  EXPECT_EQ(r.acceleration.count, 1);
  EXPECT_EQ(r.acceleration.worst.t_s, 1);
  EXPECT_EQ(r.acceleration.worst.component, "up");
  EXPECT_EQ(r.acceleration.worst.value, 2);
  EXPECT_EQ(r.cap_violations(), 2);
  EXPECT_EQ(r.violations(), 2);
  EXPECT_TRUE(r.velocity_given);
  EXPECT_TRUE(r.acceleration_given);
}

TEST(Audit, CapToleranceIsRelativePlusAbsolute) {
  // v_hor cap 3: 3 (1 + 5e-7) is within 1e-6 relative, 3 (1 + 2e-6) is not;
  // descent cap 1.5: 1.5 (1 + 1e-6) + 5e-10 is within 1e-6 relative + 1e-9.
  Traj tr;
  tr.t = {0, 1, 2};
  tr.p = {{{0, 0, 10}}, {{0, 0, 10}}, {{0, 0, 10}}};
  tr.v = {{{3 * (1 + 5e-7), 0, 0}}, {{3 * (1 + 2e-6), 0, 0}}, {{0, 0, -1.5 * (1 + 1e-6) - 5e-10}}};
  AuditConfig c = config();
  c.sheep_limits = {3, 2, 1.5, kRi, kRi, kRi};
  Traj tr2 = tr;
  const AuditReport r = audit(tr, c);
  EXPECT_EQ(r.speed.count, 1);
  EXPECT_EQ(r.speed.worst.t_s, 1);
  c.cap_tolerance_rel = 1e-5;
  EXPECT_EQ(audit(tr2, c).speed.count, 0);
  c.cap_tolerance_rel = 0;
  c.cap_tolerance_abs = 0;
  EXPECT_EQ(audit(tr2, c).speed.count, 3);
}

TEST(Audit, SpeedAndAccelerationFromFiniteDifferences) {
  // Positions only, x = 0, 1, 4, 9 (t = 0..3): v = 1, 3, 5 on the intervals
  // (at t = 0, 1, 2), a = 2 at t = 0 and 1.
  Traj tr;
  tr.t = {0, 1, 2, 3};
  for (double x : {0.0, 1.0, 4.0, 9.0}) tr.p.push_back({{x, 0, 10}});
  AuditConfig c = config();
  c.sheep_limits = {3, 2, 1.5, 1.5, 1.5, 1.5};
  const AuditReport r = audit(tr, c);
  EXPECT_FALSE(r.velocity_given);
  EXPECT_EQ(r.speed.count, 1);  // 5 m/s over [2, 3]
  EXPECT_EQ(r.speed.worst.t_s, 2);
  EXPECT_EQ(r.speed.worst.value, 5);
  EXPECT_EQ(r.acceleration.count, 2);  // 2 m/s^2 at t = 0 and 1
  EXPECT_EQ(r.acceleration.worst.value, 2);
  // With the velocity columns, a = dv/dt forward: v = 1, 3, 3, 3 gives 2 at t = 0.
  tr.v = {{{1, 0, 0}}, {{3, 0, 0}}, {{3, 0, 0}}, {{3, 0, 0}}};
  const AuditReport r2 = audit(tr, c);
  EXPECT_EQ(r2.speed.count, 0);
  EXPECT_EQ(r2.acceleration.count, 1);
  EXPECT_EQ(r2.acceleration.worst.t_s, 0);
  // Unequal spacing: the second difference uses the mean of the two intervals.
  Traj tu;
  tu.t = {0, 1, 3};
  for (double x : {0.0, 1.0, 7.0}) tu.p.push_back({{x, 0, 10}});  // v = 1, 3; a = 2 / 1.5
  c.sheep_limits.a_max_hor_mps2 = 1;
  const AuditReport r3 = audit(tu, c);
  EXPECT_EQ(r3.acceleration.count, 1);
  EXPECT_DOUBLE_EQ(r3.acceleration.worst.value, 2 / 1.5);
}

TEST(Audit, CleanTrajectoryStaysClean) {
  // A 4x4x4 lattice 3 m apart and a navigator 20 m away, all moving at
  // 1 m/s, sampled every 0.5 s, caps respected, high above the floor.
  Traj tr;
  const int n = 65;
  tr.roles.assign(n, Role::Sheep);
  tr.roles[n - 1] = Role::Navigator;
  for (int k = 0; k < 40; ++k) {
    tr.t.push_back(0.5 * k);
    std::vector<Vec3> p, v, a;
    for (int i = 0; i < n - 1; ++i)
      p.push_back(Vec3(3.0 * (i % 4), 3.0 * ((i / 4) % 4), 30 + 3.0 * (i / 16)) + Vec3(0.5 * k, 0, 0));
    p.push_back(Vec3(-20 + 0.5 * k, 0, 35));
    tr.p.push_back(p);
    tr.v.push_back(std::vector<Vec3>(n, Vec3(1, 0, 0)));
    tr.a.push_back(std::vector<Vec3>(n, Vec3::Zero()));
  }
  AuditConfig c = config();
  c.altitude_floor_m = 1;
  c.sheep_limits = {3, 2, 1.5, 2, 1.5, 1.5};
  c.navigator_limits = {6, 3, 2, 3, 2, 2};
  const AuditReport r = audit(tr, c);
  EXPECT_TRUE(r.clean()) << audit_json(r);
  EXPECT_EQ(r.violations(), 0);
  EXPECT_TRUE(r.events.empty());
  EXPECT_TRUE(r.closest_pairs.empty());
  EXPECT_FALSE(r.first_contact);
  EXPECT_DOUBLE_EQ(r.min_sheep_sheep_m, 3);
  EXPECT_DOUBLE_EQ(r.min_navigator_sheep_m, std::sqrt(20.0 * 20 + 1));
  EXPECT_EQ(r.min_altitude_m, 30);
  // The same through the CSV, with and without velocities and accelerations.
  const fs::path f = write_text("clean.csv", csv_of(tr, true));
  const AuditReport rc = audit_trajectory_file(f.string(), plan_for(c));
  EXPECT_EQ(json_without_input(rc), json_without_input(r));
  tr.v.clear();
  tr.a.clear();
  const AuditReport rd = audit(tr, c);
  EXPECT_TRUE(rd.clean()) << audit_json(rd);
  fs::remove(f);
}

TEST(Audit, InactiveAgentsTakeNoPart) {
  // Agents 0 and 1 overlap at every sample; agent 1 is inactive (delivered,
  // parked) from t = 1 on, and the head-on pair 2, 3 passes through each other
  // in [1, 2] while 3 is inactive at t = 2.
  std::vector<std::vector<AgentSample>> samples;
  for (int k = 0; k < 3; ++k) {
    std::vector<AgentSample> s(4);
    for (int i = 0; i < 4; ++i) s[i].id = i;
    s[0].p_m = Vec3(0, 0, 10);
    s[1].p_m = Vec3(0.3, 0, 10);
    s[1].active = k == 0;
    s[2].p_m = Vec3(k == 2 ? 5 : -5, 20, 10);
    s[3].p_m = Vec3(k == 2 ? -5 : 5, 20, 10);
    s[3].active = k != 2;
    samples.push_back(s);
  }
  Auditor au(config());
  for (int k = 0; k < 3; ++k) au.add_sample(k, samples[k]);
  const AuditReport r = au.finish();
  EXPECT_EQ(r.contacts.count, 1);  // (0, 1) at t = 0 only
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].t_end_s, 0);
  EXPECT_EQ(r.contacts_between.count, 0);
  // The same through add_state with an inactive list, and through a CSV.
  Auditor bs(config());
  for (int k = 0; k < 3; ++k) {
    WorldState st;
    st.n_sheep = 3;
    for (const AgentSample& a : samples[k]) st.p_m.push_back(a.p_m);
    st.v_mps.assign(4, Vec3::Zero());
    std::vector<std::uint8_t> off(4, 0);
    for (int i = 0; i < 4; ++i) off[i] = !samples[k][i].active;
    bs.add_state(k, st, std::vector<Vec3>(4, Vec3::Zero()), &off);
  }
  const AuditReport rb = bs.finish();
  EXPECT_EQ(rb.contacts.count, 1);
  EXPECT_EQ(rb.contacts_between.count, 0);
  std::string csv = "t,agent,x,y,z,delivered\n";
  for (int k = 0; k < 3; ++k)
    for (const AgentSample& a : samples[k])
      csv += std::to_string(k) + "," + std::to_string(a.id) + "," + format_number(a.p_m.x()) + "," +
             format_number(a.p_m.y()) + "," + format_number(a.p_m.z()) + "," + (a.active ? "0" : "1") + "\n";
  const fs::path f = write_text("inactive.csv", csv);
  const AuditReport rc = audit_trajectory_file(f.string(), plan_for(config()));
  EXPECT_EQ(json_without_input(rc), json_without_input(r));
  fs::remove(f);
}

// ------------------------------------------------------------ CSV input

TEST(AuditCsv, ReadsSkyherdFormatWithAnyAgentOrderAndIgnoresStep) {
  const std::string text =
      "step,t,agent,role,x,y,z,vx,vy,vz,ax,ay,az\n"
      "0,0,1,navigator,5,0,10,0,0,0,0,0,0\n"
      "0,0,0,sheep,0,0,10,0,0,0,0,0,0\n"
      "\n"
      "7,0.5,0,sheep,0,0,10,0,0,0,0,0,0\r\n"
      "7,0.5,1,navigator,0.3,0,10,0,0,0,0,0,0\n";
  const fs::path f = write_text("skyherd_format.csv", text);
  TrajectoryReader rd(f.string());
  EXPECT_TRUE(rd.has_role());
  EXPECT_TRUE(rd.has_velocity());
  EXPECT_TRUE(rd.has_acceleration());
  double t = -1;
  std::vector<AgentSample> s;
  ASSERT_TRUE(rd.next(&t, &s));
  EXPECT_EQ(t, 0);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].id, 0);
  EXPECT_EQ(s[1].id, 1);
  EXPECT_EQ(s[1].role, Role::Navigator);
  EXPECT_EQ(s[1].p_m, Vec3(5, 0, 10));
  ASSERT_TRUE(rd.next(&t, &s));
  EXPECT_EQ(t, 0.5);
  EXPECT_EQ(s[1].p_m, Vec3(0.3, 0, 10));
  EXPECT_FALSE(rd.next(&t, &s));
  const AuditReport r = audit_trajectory_file(f.string(), plan_for(config()));
  EXPECT_EQ(r.samples, 2);
  EXPECT_EQ(r.navigators, 1);
  EXPECT_EQ(r.contacts.events_by_pair[static_cast<int>(PairKind::NavigatorSheep)], 1);
  fs::remove(f);
}

TEST(AuditCsv, MinimalColumnsSparseIdsAndNavigatorId) {
  const std::string text =
      "agent , t, z,y,x,extra\n"
      "20,0,10,0,0,foo\n"
      "35,0,10,0,1,bar\n"
      "10,0,10,0,9,baz\n"
      "35,1,10,0,1,\n"
      "10,1,10,0,9,\n"
      "20,1,10,0,0.2,\n";
  const fs::path f = write_text("sparse.csv", text);
  const AuditReport r = audit_trajectory_file(f.string(), plan_for(config(), 35));
  EXPECT_EQ(r.agents, 3);
  EXPECT_EQ(r.navigators, 1);
  EXPECT_EQ(r.near_misses.count, 2);  // 20 and 35: 1 m apart at t = 0, 0.8 m at t = 1
  EXPECT_EQ(r.near_misses.worst.a, 20);
  EXPECT_EQ(r.near_misses.worst.b, 35);
  EXPECT_EQ(r.near_misses.worst.component, "navigator-sheep");
  EXPECT_EQ(r.contacts.count, 0);
  EXPECT_EQ(r.near_misses.events, 1);
  EXPECT_EQ(r.near_misses.worst.value, 0.8);
  fs::remove(f);
}

// Expects an InputError whose message starts with FILE:LINE: and contains what.
void expect_bad(const std::string& name, const std::string& text, int line, const std::string& what,
                std::optional<int> nav = {}) {
  const fs::path f = write_text(name, text);
  try {
    audit_trajectory_file(f.string(), plan_for(config(), nav));
    ADD_FAILURE() << name << ": no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    const std::string prefix = f.string() + ":" + std::to_string(line) + ": ";
    EXPECT_EQ(msg.rfind(prefix, 0), 0u) << name << ": " << msg << "\n  expected prefix " << prefix;
    EXPECT_NE(msg.find(what), std::string::npos) << name << ": " << msg << "\n  expected " << what;
  }
  fs::remove(f);
}

TEST(AuditCsv, EveryKindOfBadInputWithItsLine) {
  const std::string h = "t,agent,x,y,z\n";
  expect_bad("empty", "", 1, "empty file");
  expect_bad("no_rows", h, 2, "no data rows");
  expect_bad("missing_col", "t,agent,x,y\n0,0,1,2\n", 1, "missing column 'z'");
  expect_bad("missing_t", "agent,x,y,z\n0,1,2,3\n", 1, "missing column 't'");
  expect_bad("partial_v", "t,agent,x,y,z,vx,vz\n", 1, "missing column 'vy'");
  expect_bad("dup_col", "t,agent,x,y,z,x\n", 1, "column 'x' appears twice");
  expect_bad("field_count", h + "0,0,1,2,3\n0,1,1,2\n", 3, "expected 5 fields");
  expect_bad("non_numeric", h + "0,0,1,2,3\n0,1,1,abc,3\n", 3, "column y: 'abc' is not a number");
  expect_bad("empty_value", h + "0,0,1,,3\n", 2, "column y: empty value");
  expect_bad("nan", h + "0,0,1,2,3\n1,0,nan,2,3\n", 3, "column x: non-finite value 'nan'");
  expect_bad("inf", h + "0,0,1,2,inf\n", 2, "column z: non-finite value 'inf'");
  expect_bad("overflow", h + "0,0,1e999,2,3\n", 2, "column x: '1e999' is out of range");
  expect_bad("far", h + "0,0,1,-2e12,3\n", 2, "column y: '-2e12' is out of range");
  expect_bad("nan_t", h + "0,0,1,2,3\nnan,0,1,2,3\n", 3, "column t: non-finite");
  expect_bad("bad_id", h + "0,-1,1,2,3\n", 2, "column agent: '-1' is not an agent id");
  expect_bad("frac_id", h + "0,1.5,1,2,3\n", 2, "'1.5' is not an agent id");
  expect_bad("bad_active", "t,agent,x,y,z,active\n0,0,1,2,3,yes\n", 2, "column active: 'yes' is not 0 or 1");
  expect_bad("bad_role", "t,agent,role,x,y,z\n0,0,dog,1,2,3\n", 2, "column role: 'dog' is not a role");
  expect_bad("backwards", h + "0,0,1,2,3\n1,0,1,2,3\n0.5,0,1,2,3\n", 4, "time goes backwards: t = 0.5 after t = 1");
  expect_bad("dup_first", h + "0,0,1,2,3\n0,1,1,2,3\n0,0,1,2,3\n", 4, "duplicate row for agent 0 at t = 0 (first on line 2)");
  expect_bad("dup_later", h + "0,0,1,2,3\n0,1,5,2,3\n1,1,1,2,3\n1,0,1,2,3\n1,1,1,2,3\n", 6,
             "duplicate row for agent 1 at t = 1 (first on line 4)");
  // A missing agent is reported at the first line of its sample.
  expect_bad("missing_agent", h + "0,0,1,2,3\n0,1,5,2,3\n0,2,9,2,3\n1,2,9,2,3\n1,0,1,2,3\n2,0,1,2,3\n2,1,5,2,3\n2,2,9,2,3\n",
             5, "the sample at t = 1 has no row for agent 1");
  expect_bad("missing_at_end", h + "0,0,1,2,3\n0,1,5,2,3\n1,1,5,2,3\n", 4, "has no row for agent 0");
  expect_bad("extra_agent", h + "0,0,1,2,3\n1,0,1,2,3\n1,7,1,2,3\n", 4, "agent 7 is not in the first sample");
  expect_bad("role_change", "t,agent,role,x,y,z\n0,0,sheep,1,2,3\n1,0,navigator,1,2,3\n", 3,
             "agent 0 has role navigator here but sheep");
  expect_bad("nav_id", h + "0,0,1,2,3\n", 2, "navigator id 4 (--navigator-id) is not an agent", 4);
  // Error after many good lines: the line number still counts every line.
  std::string longer = h;
  for (int k = 0; k < 1000; ++k) longer += std::to_string(k) + ",0,1,2,3\n";
  longer += "1000,0,1,2,x\n";
  expect_bad("late", longer, 1002, "column z: 'x' is not a number");
  // A file that does not exist.
  try {
    audit_trajectory_file("/nonexistent/trajectory.csv", plan_for(config()));
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/trajectory.csv: cannot open"), std::string::npos);
  }
}

TEST(AuditCsv, LongLinesAndNoFinalNewline) {
  std::string text = "t,agent,x,y,z," + std::string(3 << 20, 'c') + "\n0,0,1,2,3,\n0,1,1,2,4,";
  const fs::path f = write_text("long.csv", text);
  const AuditReport r = audit_trajectory_file(f.string(), plan_for(config()));
  EXPECT_EQ(r.agents, 2);
  EXPECT_EQ(r.near_misses.count, 1);
  fs::remove(f);
}

// ------------------------------------------------------------ settings

TEST(AuditSettings, ScenarioThenFlags) {
  const std::string paper = std::string(SKYHERD_SOURCE_DIR) + "/scenarios/paper_dispersed.yaml";
  AuditSettings s;
  s.scenario = paper;
  s.r_safe_m = 2.0;
  s.caps[1][kAMaxDown] = 9;
  const AuditPlan p = plan_audit(s);
  EXPECT_EQ(p.config.r_indiv_m, 0.25);
  EXPECT_EQ(p.config.r_safe_m, 2.0);
  EXPECT_EQ(p.config.altitude_floor_m, 1.0);
  EXPECT_EQ(p.config.sheep_limits.v_max_hor_mps, 3.0);
  EXPECT_EQ(p.config.navigator_limits.a_max_down_mps2, 9);
  EXPECT_EQ(p.config.navigator_limits.a_max_up_mps2, 2);
  ASSERT_TRUE(p.read.navigator_id);
  EXPECT_EQ(*p.read.navigator_id, 14);
  s.navigator_id = 3;
  EXPECT_EQ(*plan_audit(s).read.navigator_id, 3);

  AuditSettings none;
  EXPECT_THROW(plan_audit(none), InputError);
  none.r_indiv_m = 0.3;
  EXPECT_THROW(plan_audit(none), InputError);  // no r_safe
  none.r_safe_m = 0.2;
  EXPECT_THROW(plan_audit(none), InputError);  // r_safe < r_indiv
  none.r_safe_m = 0.5;
  const AuditPlan q = plan_audit(none);
  EXPECT_EQ(q.config.altitude_floor_m, -INFINITY);
  EXPECT_EQ(q.config.sheep_limits.v_max_hor_mps, INFINITY);
  EXPECT_FALSE(q.read.navigator_id);
  none.caps[0][kVMaxUp] = -1;
  EXPECT_THROW(plan_audit(none), InputError);
}

// ------------------------------------------------------------ brute force

struct Brute {
  std::int64_t contacts = 0, contact_events = 0, ground = 0;
  std::int64_t near = 0, near_events = 0;
  std::int64_t between = 0, near_between = 0;
  std::vector<std::tuple<double, int, int>> closest;  // (d, a, b), all pairs below 2 r_safe
  double min_ss = INFINITY, min_ns = INFINITY;
  std::int64_t speed = 0, accel = 0;
};

Brute brute_force(const Traj& tr, const AuditConfig& c) {
  Brute b;
  const int n = static_cast<int>(tr.p[0].size());
  const double ri = 2 * c.r_indiv_m, rs = 2 * c.r_safe_m;
  std::map<std::pair<int, int>, double> pair_min;
  std::map<std::pair<int, int>, int> prev_state;  // 0 none, 1 near, 2 contact (ground: key (i, -1))
  auto is_nav = [&](int i) { return !tr.roles.empty() && tr.roles[i] == Role::Navigator; };
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    const auto& p = tr.p[k];
    std::map<std::pair<int, int>, int> state;
    for (int i = 0; i < n; ++i) {
      if (p[i].z() < c.r_indiv_m) {
        ++b.contacts;
        ++b.ground;
        state[{i, -1}] = 2;
      }
      for (int j = i + 1; j < n; ++j) {
        const double d = (p[i] - p[j]).norm();
        if (!is_nav(i) && !is_nav(j)) b.min_ss = std::min(b.min_ss, d);
        if (is_nav(i) != is_nav(j)) b.min_ns = std::min(b.min_ns, d);
        if (d < ri) {
          ++b.contacts;
          state[{i, j}] = 2;
        } else if (d < rs) {
          ++b.near;
          state[{i, j}] = 1;
        }
        if (d < rs) {
          auto it = pair_min.find({i, j});
          if (it == pair_min.end() || d < it->second) pair_min[{i, j}] = d;
        }
      }
    }
    for (const auto& [key, st] : state) {
      auto it = prev_state.find(key);
      if (it == prev_state.end() || it->second != st) ++(st == 2 ? b.contact_events : b.near_events);
    }
    if (k > 0) {
      const auto& q = tr.p[k - 1];
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
          const Vec3 dp = q[i] - q[j], e = p[i] - p[j], dv = e - dp;
          const double d0 = dp.norm(), d1 = e.norm();
          double dm = std::min(d0, d1);
          bool interior = false;
          if (dv.squaredNorm() > 0) {
            const double s = -dp.dot(dv) / dv.squaredNorm();
            if (s > 0 && s < 1 && (dp + s * dv).norm() < dm) {
              dm = (dp + s * dv).norm();
              interior = true;
            }
          }
          if (dm < rs) {
            auto it = pair_min.find({i, j});
            if (it == pair_min.end() || dm < it->second) pair_min[{i, j}] = dm;
          }
          if (!interior) continue;
          if (dm < ri) {
            if (d0 >= ri && d1 >= ri) ++b.between;
          } else if (dm < rs && d0 >= rs && d1 >= rs) {
            ++b.near_between;
          }
        }
    }
    prev_state = state;
  }
  for (const auto& [key, d] : pair_min) b.closest.emplace_back(d, key.first, key.second);
  std::sort(b.closest.begin(), b.closest.end());
  return b;
}

// Random agents in a box, some moving fast (teleport-like jumps of ~15 m)
// and some near the ground, sampled coarsely: many contacts, near misses and
// pass-throughs.
Traj random_traj(std::uint64_t seed, int n, int samples, int fast_every = 13) {
  Rng rng(seed);
  Traj tr;
  tr.roles.assign(n, Role::Sheep);
  for (int i = 0; i < n; i += 17) tr.roles[i] = Role::Navigator;
  std::vector<Vec3> p(n), v(n);
  for (int i = 0; i < n; ++i) {
    p[i] = Vec3(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(0, 6));
    const double speed = i % fast_every == 0 ? 15 : rng.uniform(0, 1.5);
    v[i] = speed * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.3, 0.3)).normalized();
  }
  for (int k = 0; k < samples; ++k) {
    tr.t.push_back(0.7 * k + (k % 3) * 0.1);
    tr.p.push_back(p);
    for (int i = 0; i < n; ++i) {
      p[i] += v[i];
      // Stay in the box: reflect.
      for (int c = 0; c < 3; ++c) {
        const double hi = c == 2 ? 6 : 10;
        if (p[i][c] < 0 || p[i][c] > hi) {
          v[i][c] = -v[i][c];
          p[i][c] = std::clamp(p[i][c], 0.0, hi);
        }
      }
      v[i] += Vec3(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.1, 0.1));
    }
  }
  return tr;
}

TEST(AuditBruteForce, RandomTrajectoriesMatchEveryCount) {
  // Seeds 1-4: one agent in 13 jumps ~15 m per sample (more than 1 %: the
  // grid's reach grows to cover them). Seeds 5-6: fewer than 1 % do (paired
  // with everyone directly, the grid stays fine).
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u, 6u}) {
    const int n = seed <= 4 ? 120 + 30 * static_cast<int>(seed) : 450;
    const Traj tr = random_traj(seed, n, 14, seed <= 4 ? 13 : 150);
    AuditConfig c = config(0.2, 0.45);
    c.closest_pairs = 25;
    const AuditReport r = audit(tr, c);
    const Brute b = brute_force(tr, c);
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_EQ(r.contacts.count, b.contacts);
    EXPECT_EQ(r.contacts.events, b.contact_events);
    EXPECT_EQ(r.contacts.events_by_pair[static_cast<int>(PairKind::Ground)] > 0, b.ground > 0);
    EXPECT_EQ(r.near_misses.count, b.near);
    EXPECT_EQ(r.near_misses.events, b.near_events);
    EXPECT_EQ(r.contacts_between.count, b.between);
    EXPECT_EQ(r.near_misses_between.count, b.near_between);
    EXPECT_GT(b.contacts, 20);
    EXPECT_GT(b.between, 5);
    EXPECT_GT(b.near_between, 5);
    EXPECT_DOUBLE_EQ(r.min_sheep_sheep_m, b.min_ss);
    EXPECT_DOUBLE_EQ(r.min_navigator_sheep_m, b.min_ns);
    // The closest pairs: the first 25 of all pairs below 2 r_safe.
    ASSERT_EQ(r.closest_pairs.size(), std::min<std::size_t>(25, b.closest.size()));
    for (std::size_t k = 0; k < r.closest_pairs.size(); ++k) {
      EXPECT_NEAR(r.closest_pairs[k].min_distance_m, std::get<0>(b.closest[k]), 1e-12) << k;
      EXPECT_EQ(r.closest_pairs[k].a, std::get<1>(b.closest[k])) << k;
      EXPECT_EQ(r.closest_pairs[k].b, std::get<2>(b.closest[k])) << k;
    }
    // Every event is counted; none kept twice.
    EXPECT_EQ(static_cast<std::int64_t>(r.events.size()), r.contacts.events + r.near_misses.events +
                                                              r.contacts_between.events +
                                                              r.near_misses_between.events);
  }
}

TEST(AuditBruteForce, ClosestApproachAgreesWithDenseSampling) {
  const Traj tr = random_traj(11, 60, 6);
  AuditConfig c = config(0.2, 0.6);
  c.closest_pairs = 1000000;  // every pair below 2 r_safe
  const AuditReport r = audit(tr, c);
  // Dense sampling of each straight segment never finds a pair closer than
  // the reported minimum, and comes within the sampling error of it.
  std::map<std::pair<int, int>, double> dense;
  for (std::size_t k = 1; k < tr.t.size(); ++k)
    for (int i = 0; i < 60; ++i)
      for (int j = i + 1; j < 60; ++j)
        for (int m = 0; m <= 4000; ++m) {
          const double s = m / 4000.0;
          const Vec3 pi = tr.p[k - 1][i] + s * (tr.p[k][i] - tr.p[k - 1][i]);
          const Vec3 pj = tr.p[k - 1][j] + s * (tr.p[k][j] - tr.p[k - 1][j]);
          const double d = (pi - pj).norm();
          auto it = dense.find({i, j});
          if (it == dense.end() || d < it->second) dense[{i, j}] = d;
        }
  ASSERT_FALSE(r.closest_pairs.empty());
  for (const PairMinimum& pm : r.closest_pairs) {
    const double d = dense.at({pm.a, pm.b});
    EXPECT_LE(pm.min_distance_m, d + 1e-12);
    EXPECT_GT(pm.min_distance_m, d - 0.02);
  }
  for (const auto& [key, d] : dense)
    if (d < 2 * c.r_safe_m - 0.02) {
      const bool listed = std::any_of(r.closest_pairs.begin(), r.closest_pairs.end(), [&](const PairMinimum& pm) {
        return pm.a == key.first && pm.b == key.second;
      });
      EXPECT_TRUE(listed) << key.first << "-" << key.second << " at " << d;
    }
}

TEST(AuditBruteForce, FiniteDifferenceCapsMatch) {
  const Traj tr = random_traj(5, 80, 10);
  AuditConfig c = config(0.2, 0.45);
  c.sheep_limits = {1.0, 0.3, 0.3, 0.3, 0.2, 0.2};
  c.navigator_limits = {10, 1, 1, 1, 1, 1};
  const AuditReport r = audit(tr, c);
  std::int64_t speed = 0, accel = 0;
  const MotionLimits tol[2] = {
      {1.0 * (1 + 1e-6) + 1e-9, 0.3 * (1 + 1e-6) + 1e-9, 0.3 * (1 + 1e-6) + 1e-9, 0.3 * (1 + 1e-6) + 1e-9,
       0.2 * (1 + 1e-6) + 1e-9, 0.2 * (1 + 1e-6) + 1e-9},
      {10 * (1 + 1e-6) + 1e-9, 1 * (1 + 1e-6) + 1e-9, 1 * (1 + 1e-6) + 1e-9, 1 * (1 + 1e-6) + 1e-9,
       1 * (1 + 1e-6) + 1e-9, 1 * (1 + 1e-6) + 1e-9}};
  auto over = [](const Vec3& x, double hor, double up, double down) {
    return std::sqrt(x.x() * x.x() + x.y() * x.y()) > hor || x.z() > up || -x.z() > down;
  };
  const int n = 80;
  for (std::size_t k = 0; k + 1 < tr.t.size(); ++k)
    for (int i = 0; i < n; ++i) {
      const MotionLimits& l = tol[tr.roles[i] == Role::Navigator];
      const double h = tr.t[k + 1] - tr.t[k];
      const Vec3 v = (tr.p[k + 1][i] - tr.p[k][i]) / h;
      speed += over(v, l.v_max_hor_mps, l.v_max_up_mps, l.v_max_down_mps);
      if (k + 2 < tr.t.size()) {
        const double h2 = tr.t[k + 2] - tr.t[k + 1];
        const Vec3 v2 = (tr.p[k + 2][i] - tr.p[k + 1][i]) / h2;
        accel += over((v2 - v) / ((h + h2) / 2), l.a_max_hor_mps2, l.a_max_up_mps2, l.a_max_down_mps2);
      }
    }
  EXPECT_EQ(r.speed.count, speed);
  EXPECT_EQ(r.acceleration.count, accel);
  EXPECT_GT(speed, 50);
  EXPECT_GT(accel, 50);
}

TEST(AuditBruteForce, CsvEqualsDirectFeedAndRowOrderDoesNotMatter) {
  const Traj tr = random_traj(9, 90, 8);
  AuditConfig c = config(0.2, 0.45);
  const AuditReport direct = audit(tr, c);
  const std::string text = csv_of(tr, true);
  const fs::path f = write_text("rand.csv", text);
  EXPECT_EQ(json_without_input(audit_trajectory_file(f.string(), plan_for(c))), json_without_input(direct));
  // Shuffle the rows within each sample.
  std::istringstream in(text);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  Rng rng(3);
  const std::size_t n = 90;
  for (std::size_t k = 0; k < rows.size(); k += n)
    for (std::size_t i = n - 1; i > 0; --i)
      std::swap(rows[k + i], rows[k + static_cast<std::size_t>(rng.uniform() * (i + 1))]);
  std::string shuffled = header + "\n";
  for (const std::string& r : rows) shuffled += r + "\n";
  const fs::path g = write_text("rand_shuffled.csv", shuffled);
  EXPECT_EQ(json_without_input(audit_trajectory_file(g.string(), plan_for(c))), json_without_input(direct));
  fs::remove(f);
  fs::remove(g);
}

// ------------------------------------------------------------ outputs

TEST(AuditOutput, JsonAndMarkdownCarryEveryCheck) {
  Traj tr;
  tr.t = {0, 1, 2};
  tr.p = {{{-5, 0, 10}, {5, 0, 10}, {0, 30, 5}}, {{5, 0, 10}, {-5, 0, 10}, {0, 30, 0.1}},
          {{-5, 0, 10}, {5, 0, 10}, {0, 30, 5}}};
  AuditConfig c = config();
  c.altitude_floor_m = 1;
  AuditReport r = audit(tr, c);
  r.input = "x.csv";
  const auto j = nlohmann::json::parse(audit_json(r));
  EXPECT_EQ(j["clean"], false);
  EXPECT_EQ(j["violations"], r.violations());
  for (const char* k : {"contacts", "near_misses", "contacts_between_samples", "near_misses_between_samples",
                        "speed", "acceleration", "altitude"})
    EXPECT_TRUE(j["checks"].contains(k)) << k;
  EXPECT_EQ(j["checks"]["contacts_between_samples"]["count"], 2);
  EXPECT_EQ(j["checks"]["contacts"]["events_by_pair"]["ground"], 1);
  EXPECT_EQ(j["checks"]["altitude"]["worst"]["z_m"], 0.1);
  EXPECT_EQ(j["checks"]["speed"]["checked"], false);
  EXPECT_TRUE(j["config"]["altitude_floor_m"].is_number());
  EXPECT_TRUE(j["config"]["sheep_limits"]["v_max_hor_mps"].is_null());
  EXPECT_EQ(j["first_contact"]["kind"], "contact_between_samples");
  EXPECT_EQ(j["closest_pairs"].size(), 1u);
  EXPECT_EQ(j["events"].size(), r.events.size());
  EXPECT_EQ(j["events"][0]["agents"].size(), 2u);
  const std::string md = audit_markdown(r);
  for (const char* k : {"# Collision-safety audit", "## Checks", "## Closest pairs", "## Events",
                        "contact_between_samples", "2 / ground", "violations"})
    EXPECT_NE(md.find(k), std::string::npos) << k;
}

TEST(AuditOutput, EventsBeyondTheLimitAreCountedNotKept) {
  Traj tr = random_traj(2, 100, 10);
  AuditConfig c = config(0.2, 0.45);
  const AuditReport all = audit(tr, c);
  c.max_events = 3;
  const AuditReport few = audit(tr, c);
  EXPECT_EQ(few.events.size(), 3u);
  EXPECT_TRUE(few.events_truncated);
  EXPECT_FALSE(all.events_truncated);
  EXPECT_EQ(few.violations(), all.violations());
  ASSERT_TRUE(few.first_contact && all.first_contact);
  EXPECT_EQ(few.first_contact->t_start_s, all.first_contact->t_start_s);
}

// ------------------------------------------------------------ skyherd run

TEST(AuditRun, AddStateEqualsAddSample) {
  const Traj tr = random_traj(4, 40, 6);
  AuditConfig c = config(0.2, 0.45);
  Auditor a(c), b(c);
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    WorldState st;
    st.n_sheep = 39;
    st.p_m = tr.p[k];
    st.v_mps.assign(40, Vec3(0.1, 0, 0));
    const std::vector<Vec3> acc(40, Vec3(0, 0, 0.01));
    a.add_state(tr.t[k], st, acc);
    std::vector<AgentSample> s(40);
    for (int i = 0; i < 40; ++i) {
      s[i].id = i;
      s[i].role = i == 39 ? Role::Navigator : Role::Sheep;
      s[i].p_m = tr.p[k][i];
      s[i].v_mps = st.v_mps[i];
      s[i].a_mps2 = acc[i];
    }
    std::reverse(s.begin(), s.end());
    b.add_sample(tr.t[k], s);
  }
  EXPECT_EQ(audit_json(a.finish()), audit_json(b.finish()));
}

TEST(AuditRun, PaperRunIsCleanAndAgreesWithItsSummary) {
  const std::string paper = std::string(SKYHERD_SOURCE_DIR) + "/scenarios/paper_dispersed.yaml";
  const Scenario s = load_scenario(paper, {"navigator.type=strombom", "duration=60"});
  const fs::path out = scratch("paper_run");
  run_scenario(s, {out.string(), false});
  AuditSettings set;
  set.scenario = (out / "scenario.yaml").string();
  const AuditReport r = audit_trajectory_file((out / "trajectory.csv").string(), plan_audit(set));
  const auto sum = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_EQ(r.agents, 15);
  EXPECT_EQ(r.navigators, 1);
  EXPECT_EQ(r.samples, sum["steps"].get<std::int64_t>() + 1);
  EXPECT_TRUE(r.clean()) << audit_markdown(r);
  EXPECT_EQ(r.min_sheep_sheep_m, sum["min_sheep_sheep_distance_m"].get<double>());
  EXPECT_EQ(r.min_navigator_sheep_m, sum["min_navigator_sheep_distance_m"].get<double>());
  EXPECT_EQ(r.min_altitude_m, sum["min_altitude_m"].get<double>());
  EXPECT_EQ(r.contacts.events, sum["contact_events"].get<std::int64_t>());
  EXPECT_EQ(r.cap_violations(), sum["cap_violations"].get<std::int64_t>());
  fs::remove_all(out);
}

// ------------------------------------------------------------ the command

// Parses "audit ARGS" as the CLI would and runs it; returns the exit status.
int run_audit_cli(const std::string& args) {
  CLI::App app{"skyherd"};
  app.require_subcommand(1);
  std::function<int()> action;
  add_audit_command(app, &action);
  app.parse("audit " + args, false);
  EXPECT_TRUE(action);
  return action ? action() : -1;
}

TEST(AuditCommand, ExitStatusesAndOutputs) {
  const std::string h = "t,agent,x,y,z\n";
  const fs::path clean = write_text("cli_clean.csv", h + "0,0,0,0,10\n0,1,5,0,10\n1,0,0,0,10\n1,1,5,0,10\n");
  const fs::path dirty = write_text("cli_dirty.csv", h + "0,0,-5,0,10\n0,1,5,0,10\n1,0,5,0,10\n1,1,-5,0,10\n");
  const fs::path bad = write_text("cli_bad.csv", h + "0,0,0,0,10\n1,0,0,0,nan\n");
  const fs::path out = scratch("cli_out");
  EXPECT_EQ(run_audit_cli(clean.string() + " --r-indiv 0.25 --r-safe 0.75 --out " + out.string()), 0);
  ASSERT_TRUE(fs::exists(out / "audit.json"));
  ASSERT_TRUE(fs::exists(out / "audit.md"));
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "audit.json"))["clean"], true);
  // An earlier audit is replaced only with --overwrite.
  EXPECT_EQ(run_audit_cli(dirty.string() + " --r-indiv 0.25 --r-safe 0.75 --out " + out.string()), 2);
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "audit.json"))["clean"], true);
  // Violations (a pass-through between the samples): 1, and the directory is replaced.
  EXPECT_EQ(run_audit_cli(dirty.string() + " --r-indiv 0.25 --r-safe 0.75 --overwrite --out " + out.string()), 1);
  const auto j = nlohmann::json::parse(read_text(out / "audit.json"));
  EXPECT_EQ(j["checks"]["contacts_between_samples"]["count"], 1);
  // Flags set the caps: 10 m/s is over --sheep-v-max-hor 3.
  EXPECT_EQ(run_audit_cli(clean.string() + " --r-indiv 0.25 --r-safe 0.75 --sheep-v-max-hor 3 --overwrite --out " +
                          out.string()),
            0);
  EXPECT_EQ(run_audit_cli(dirty.string() + " --r-indiv 0.01 --r-safe 0.01 --sheep-v-max-hor 3 --overwrite --out " +
                          out.string()),
            1);
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "audit.json"))["checks"]["speed"]["count"], 2);
  // Bad input: 2, and the previous outputs stay as they were.
  const std::string before = read_text(out / "audit.json");
  EXPECT_EQ(run_audit_cli(bad.string() + " --r-indiv 0.25 --r-safe 0.75 --overwrite --out " + out.string()), 2);
  EXPECT_EQ(run_audit_cli(clean.string() + " --overwrite --out " + out.string()), 2);  // no radii
  EXPECT_EQ(run_audit_cli("/nonexistent.csv --r-indiv 0.25 --r-safe 0.75 --overwrite --out " + out.string()), 2);
  EXPECT_EQ(read_text(out / "audit.json"), before);
  // With the scenario: its radii and caps, agent 14 the navigator.
  const std::string paper = std::string(SKYHERD_SOURCE_DIR) + "/scenarios/paper_dispersed.yaml";
  EXPECT_EQ(run_audit_cli(clean.string() + " --scenario " + paper + " --navigator-id 1 --overwrite --out " + out.string()), 0);
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "audit.json"))["navigators"], 1);
  EXPECT_EQ(run_audit_cli(clean.string() + " --scenario " + paper + " --overwrite --out " + out.string()), 2);  // no agent 14
  for (const fs::path& p : {clean, dirty, bad}) fs::remove(p);
  fs::remove_all(out);
}

}  // namespace
}  // namespace skyherd
