// End to end: the paper scenario through the runner and the CLI, the idle
// navigator's flock coming to rest, byte-identical reruns, exit statuses.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/runner.hpp"
#include "sim/simulation.hpp"
#include "scenarios/scenario_io.hpp"

namespace fs = std::filesystem;

#include "tests/test_support.hpp"

namespace skyherd {
namespace {

const std::string kPaper = std::string(SKYHERD_SOURCE_DIR) + "/scenarios/paper_dispersed.yaml";

std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

fs::path scratch(const std::string& name) { return test::scratch_path("e2e", name); }

// Runs the CLI; returns its exit status, stderr in *err.
int run_cli(const std::string& args, std::string* err) {
  const fs::path err_file = scratch("stderr.txt");
  const std::string cmd = std::string(SKYHERD_BINARY) + " " + args + " -q 2>" + err_file.string() + " >/dev/null";
  const int rc = std::system(cmd.c_str());
  *err = read_file(err_file);
  fs::remove(err_file);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(EndToEnd, PaperScenarioWithStrombomWritesEveryOutput) {
  const Scenario s = load_scenario(kPaper, {"navigator.type=strombom"});
  const fs::path out = scratch("paper");
  const RunSummary r = run_scenario(s, {out.string(), false});
  for (const char* f : {"scenario.yaml", "trajectory.csv", "events.csv", "summary.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto j = nlohmann::json::parse(read_file(out / "summary.json"));
  for (const char* key : {"success", "completion_time_s", "steps", "n_sheep", "controller", "seed",
                          "min_sheep_sheep_distance_m", "min_navigator_sheep_distance_m",
                          "min_altitude_m", "contact_events", "cap_violations", "wall_time_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["n_sheep"], 14);
  EXPECT_EQ(j["controller"], "strombom");
  EXPECT_EQ(j["cap_violations"], 0);
  EXPECT_EQ(j["steps"], r.steps);
  // One row per agent per step, plus the header.
  const std::string traj = read_file(out / "trajectory.csv");
  EXPECT_EQ(traj.substr(0, traj.find('\n')), "step,t,agent,role,x,y,z,vx,vy,vz,ax,ay,az");
  const long rows = std::count(traj.begin(), traj.end(), '\n') - 1;
  EXPECT_EQ(rows, (r.steps + 1) * 15);
  // The resolved scenario reproduces the run alone.
  const Scenario again = load_scenario((out / "scenario.yaml").string());
  const fs::path out2 = scratch("paper_again");
  run_scenario(again, {out2.string(), false});
  EXPECT_EQ(read_file(out2 / "trajectory.csv"), traj);
  fs::remove_all(out);
  fs::remove_all(out2);
}

TEST(EndToEnd, IdleNavigatorLetsTheSheepComeToRestWithoutContact) {
  const Scenario s = load_scenario(kPaper, {"navigator.type=idle", "duration=200"});
  Simulation sim(s);
  do {
    ASSERT_TRUE(sim.contacts().empty()) << "contact at step " << sim.state().step;
  } while (sim.step());
  for (int i = 0; i < s.sheep.count; ++i)
    EXPECT_LT(sim.state().v_mps[i].norm(), 1e-3) << "sheep " << i;
}

TEST(EndToEnd, TwoRunsGiveIdenticalBytes) {
  const fs::path a = scratch("det_a"), b = scratch("det_b");
  std::string err;
  ASSERT_EQ(run_cli("run " + kPaper + " --out " + a.string() + " --set duration=40", &err), 0) << err;
  ASSERT_EQ(run_cli("run " + kPaper + " --out " + b.string() + " --set duration=40", &err), 0) << err;
  EXPECT_EQ(read_file(a / "trajectory.csv"), read_file(b / "trajectory.csv"));
  EXPECT_EQ(read_file(a / "events.csv"), read_file(b / "events.csv"));
  EXPECT_EQ(read_file(a / "scenario.yaml"), read_file(b / "scenario.yaml"));
  // A different seed moves the sheep.
  const fs::path c = scratch("det_c");
  ASSERT_EQ(run_cli("run " + kPaper + " --out " + c.string() + " --set duration=40 --seed 99", &err), 0);
  EXPECT_NE(read_file(a / "trajectory.csv"), read_file(c / "trajectory.csv"));
  for (const auto& p : {a, b, c}) fs::remove_all(p);
}

TEST(EndToEnd, BadInputExitsTwoAndCreatesNoDirectory) {
  const fs::path out = scratch("bad");
  std::string err;
  EXPECT_EQ(run_cli("run " + kPaper + " --out " + out.string() + " --set sheep.count=0", &err), 2);
  EXPECT_NE(err.find("sheep.count"), std::string::npos) << err;
  EXPECT_NE(err.find("--set:1:"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run_cli("run /nonexistent/x.yaml --out " + out.string(), &err), 2) << err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(EndToEnd, NonFiniteStateExitsThreeNamingAgentAndStep) {
  // A cohesion weight near DBL_MAX overflows the reference velocity of every
  // sheep with a neighbour at step 0 (1e308 times a few metres is inf).
  const fs::path out = scratch("nonfinite");
  std::string err;
  const int rc = run_cli("run " + kPaper + " --out " + out.string() +
                             " --set sheep.model.w_coh=1e308",
                         &err);
  EXPECT_EQ(rc, 3) << err;
  EXPECT_NE(err.find("non-finite"), std::string::npos) << err;
  EXPECT_NE(err.find("sheep agent"), std::string::npos) << err;
  EXPECT_NE(err.find("at step 0"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(e.path().filename().string().find("." + out.filename().string() + ".tmp"), std::string::npos);
}

}  // namespace
}  // namespace skyherd
