// Every input is checked before it is used, and reported as one structured
// InputError (core/errors.hpp): render.* only through the scenario schema,
// bounds on positions, caps and the planner's sizes, files that are not
// regular or too large, characters and tags YAML text must not hold, strict
// numbers in every CSV, seeds, cut values, deep nesting and aliases.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "apps/render_command.hpp"
#include "apps/runner.hpp"
#include "audit/trajectory_reader.hpp"
#include "core/errors.hpp"
#include "core/number_parse.hpp"
#include "render/run_reader.hpp"
#include "scenarios/scenario_io.hpp"
#include "scenarios/sweep_io.hpp"
#include "tests/test_support.hpp"

namespace skyherd {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::scenario_error;
using test::shell;
using test::starts_with;

const std::string kSource = SKYHERD_SOURCE_DIR;
const std::string kPaper = kSource + "/scenarios/paper_dispersed.yaml";
const std::string kSkyherd = SKYHERD_BINARY;

fs::path scratch(const std::string& name) { return test::scratch_path("inputs", name); }

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// Lines: 1 seed, 2 dt, ... 6 count, 9 positions, 10 navigator.
const std::string& kSmall = test::kTwoSheepIdle;

// The InputError of parsing text (with overrides); fails the test when it loads.
InputError error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_scenario(text, "bad.yaml", overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "loaded:\n" << text;
  return InputError("");
}

// ------------------------------------------------------------ what ships still loads

TEST(InputShipped, EveryShippedScenarioAndSweepLoadsAndTheResolvedFileToo) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(kSource + "/scenarios"))
    if (entry.path().extension() == ".yaml") {
      const Scenario s = load_scenario(entry.path().string());
      EXPECT_EQ(to_yaml(parse_scenario(to_yaml(s), "resolved.yaml")), to_yaml(s)) << entry.path();
      ++n;
    }
  for (const auto& entry : fs::directory_iterator(kSource + "/sweeps"))
    if (entry.path().extension() == ".yaml") {
      EXPECT_NO_THROW(load_sweep(entry.path().string())) << entry.path();
      ++n;
    }
  EXPECT_GE(n, 7);
}

// ------------------------------------------------------------ the error type

TEST(InputErrorType, FieldsAndTheOneFormat) {
  const InputError e("s.yaml", 12, 3, "sheep.count", "0 is out of range", "an integer from 1 to 10");
  EXPECT_EQ(e.file(), "s.yaml");
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.column(), 3);
  EXPECT_EQ(e.key(), "sheep.count");
  EXPECT_EQ(e.problem(), "0 is out of range");
  EXPECT_EQ(e.allowed(), "an integer from 1 to 10");
  EXPECT_EQ(e.format(), "s.yaml:12:3: sheep.count: 0 is out of range (an integer from 1 to 10)");
  EXPECT_EQ(std::string(e.what()), e.format());
  EXPECT_EQ(e.message(), "sheep.count: 0 is out of range (an integer from 1 to 10)");
  // Absent parts are left out with their separator.
  EXPECT_EQ(InputError("t.csv", 4, 0, "", "column x: 'a' is not a number").format(),
            "t.csv:4: column x: 'a' is not a number");
  EXPECT_EQ(InputError("", 0, 0, "--seed", "-1 is out of range", "an integer").format(),
            "--seed: -1 is out of range (an integer)");
  EXPECT_EQ(InputError("plain message").format(), "plain message");
}

TEST(InputErrorType, TheLoaderFillsTheFields) {
  // "  count: 0" on line 6: the value at column 10.
  const InputError e = error_of(test::replace_first(kSmall, "count: 2", "count: 0"));
  EXPECT_EQ(e.file(), "bad.yaml");
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.column(), 10);
  EXPECT_EQ(e.key(), "sheep.count");
  EXPECT_EQ(e.problem(), "0 is out of range");
  EXPECT_EQ(e.allowed(), "an integer from 1 to 1000000");
  // An override: file "--set", line its position, column in the override.
  const InputError o = error_of(kSmall, {"seed=1", "dt=-1"});
  EXPECT_EQ(o.file(), "--set");
  EXPECT_EQ(o.line(), 2);
  EXPECT_EQ(o.column(), 4);
  EXPECT_EQ(o.key(), "dt");
}

// An error inside an axis value points at the node it is about, not at the
// start of the value (the sweep loader maps the override's column back).
TEST(InputErrorType, SweepAxisValueErrorPointsAtTheInnerNode) {
  const fs::path dir = scratch("sweep_inner");
  const std::string f = (dir / "sweep.yaml").string();
  // Line 3: "  navigator.limits: [{v_max_hor: 2, v_max_up: -1}]": -1 at column 47.
  write(f, "base: " + kPaper + "\naxes:\n  navigator.limits: [{v_max_hor: 2, v_max_up: -1}]\n");
  try {
    load_sweep(f);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), f);
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 47) << e.what();
    EXPECT_EQ(e.key(), "axes.navigator.limits[0]");
    EXPECT_TRUE(starts_with(e.problem(), "navigator.limits.v_max_up: -1 is out of range")) << e.what();
  }
  fs::remove_all(dir);
}

// ------------------------------------------------------------ 1. render.* only through the schema

class RenderOverrides : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(scratch("render_run"));
    RunOptions ro;
    ro.out_dir = dir_->string();
    run_scenario(parse_scenario(kSmall, "small.yaml", {"render.width=96", "render.height=64"}), ro);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static fs::path* dir_;
};
fs::path* RenderOverrides::dir_ = nullptr;

TEST_F(RenderOverrides, RenderCommandGivesTheLoadersErrors) {
  const std::string run_yaml = (*dir_ / "scenario.yaml").string();
  for (const std::string set : {"render.width=640.0", "render.width=641", "render.widht=640",
                                "render.fps=1e3", "render.camera=drone", "render={colour: red}"}) {
    SCOPED_TRACE(set);
    std::string loader;
    try {
      load_scenario(run_yaml, {set});
      ADD_FAILURE() << "the loader accepts it";
    } catch (const InputError& e) {
      loader = e.what();
    }
    std::string out;
    EXPECT_EQ(shell(kSkyherd + " render " + dir_->string() + " -q --no-plots --set '" + set + "'", &out), 2);
    EXPECT_TRUE(contains(out, loader)) << out;
    // render_settings_for (skyherd run --video) goes through the same code.
    const Scenario s = load_scenario(run_yaml);
    try {
      render_settings_for(s, {set});
      ADD_FAILURE() << "render_settings_for accepts it";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), loader);
    }
  }
  // The exact message for 640.0: an integer is required, as in a scenario file.
  std::string out;
  shell(kSkyherd + " render " + dir_->string() + " -q --no-plots --set render.width=640.0", &out);
  EXPECT_TRUE(contains(out, "--set:1:14: render.width: expected an integer, got '640.0' (an integer from 16 to "
                            "7680, in px)"))
      << out;
}

TEST_F(RenderOverrides, CameraFlagKeepsTheSetNumbering) {
  std::string out;
  EXPECT_EQ(shell(kSkyherd + " render " + dir_->string() + " -q --no-plots --camera drone", &out), 2);
  EXPECT_TRUE(contains(out, "--camera: 'drone' is not allowed (one of: fixed, follow, orbit)")) << out;
  EXPECT_EQ(shell(kSkyherd + " render " + dir_->string() + " -q --no-plots --camera orbit --set render.fps=0", &out),
            2);
  EXPECT_TRUE(contains(out, "--set:1:12: render.fps: 0 is out of range")) << out;
  EXPECT_EQ(shell(kSkyherd + " render " + dir_->string() + " -q --no-plots --set sheep.count=3", &out), 2);
  EXPECT_TRUE(contains(out, "--set:1:1: sheep.count: only render.* keys can be set")) << out;
}

// ------------------------------------------------------------ 4. bounds

TEST(InputBounds, FarPositionsAreLocatedLoadErrors) {
  InputError e = error_of(kSmall, {"navigator.start=[0, 1e13, 30]"});
  EXPECT_EQ(e.format(),
            "--set:1:21: navigator.start[1]: 1e13 is out of range (3 finite numbers [x, y, z], each from "
            "-1000000 to 1000000, in m)");
  e = error_of(test::replace_first(kSmall, "[5, 0, 10]", "[5, 0, 1e13]"));
  EXPECT_EQ(e.line(), 9);
  EXPECT_EQ(e.key(), "sheep.placement.positions[1][2]");
  e = error_of(kSmall, {"goal.position=[-1000001, 0, 0]"});
  EXPECT_EQ(e.key(), "goal.position[0]");
  // The bound itself is allowed.
  EXPECT_EQ(scenario_error(kSmall, {"goal.position=[-1000000, 0, 1e6]"}), "");
}

TEST(InputBounds, RadiiCapsAndDuration) {
  EXPECT_TRUE(starts_with(error_of(kSmall, {"goal.radius=2e6"}).format(),
                          "--set:1:13: goal.radius: 2e6 is out of range (a finite number > 0 and <= 1000000, in m)"));
  EXPECT_TRUE(starts_with(error_of(kSmall, {"sheep.limits.v_max_hor=1001"}).format(),
                          "--set:1:24: sheep.limits.v_max_hor: 1001 is out of range (a finite number > 0 and <= "
                          "1000, in m/s)"));
  EXPECT_EQ(error_of(kSmall, {"navigator.limits.a_max_up=1e4"}).key(), "navigator.limits.a_max_up");
  EXPECT_EQ(error_of(kSmall, {"duration=1e8"}).key(), "duration");
  EXPECT_EQ(scenario_error(kSmall, {"sheep.limits.v_max_hor=1000", "duration=1e7"}), "");
}

TEST(InputBounds, FarStartOnTheCommandLineIsExit2NotAnAuditFailure) {
  const fs::path dir = scratch("far_run");
  std::string out;
  EXPECT_EQ(shell(kSkyherd + " run " + kPaper + " --out " + dir.string() + " -q --set 'navigator.start=[0,1e13,30]'",
                  &out),
            2)
      << out;
  EXPECT_TRUE(starts_with(out, "--set:1:20: navigator.start[1]: 1e13 is out of range")) << out;
  EXPECT_FALSE(fs::exists(dir));
}

// ------------------------------------------------------------ 5. sizes and files

TEST(InputSizes, PlannerAllocationsAreBoundedAtLoad) {
  const std::string dwa = test::replace_first(kSmall, "{type: idle,", "{type: dwa,");
  InputError e = error_of(dwa, {"navigator.horizon=2147483648"});
  EXPECT_EQ(e.key(), "navigator.horizon");
  EXPECT_TRUE(contains(e.problem(), "35791394133 prediction steps is too many")) << e.what();
  EXPECT_TRUE(contains(e.problem(), "GiB of memory")) << e.what();
  EXPECT_EQ(e.allowed(), "at most 100000 steps");
  // Memory: (steps + 1) x sheep x (104 + 24 threads) bytes. 1e5 steps of
  // 1000 sheep with 1 thread: 100001 * 1000 * 128 B = 1.28e10 B = 11.9 GiB.
  const std::string clustered = test::replace_first(
      test::replace_first(dwa, "count: 2", "count: 1000"),
      "    type: explicit\n    positions: [[0, 0, 10], [5, 0, 10]]\n",
      "    type: clusters\n    clusters: [{center: [0, 0, 500], spread: 400}]\n");
  e = error_of(clustered, {"navigator.horizon=6000", "navigator.prediction_dt=0.06"});
  EXPECT_EQ(e.key(), "navigator.horizon");
  EXPECT_TRUE(contains(e.problem(), "100000 prediction steps of 1000 sheep with 1 threads: the planner would need about 11.9 GiB of memory")) << e.what();
  // Candidates: 2 + 360 x 100 x 3 x 2 = 216002.
  std::string levels = "[0.01";
  for (int i = 2; i <= 100; ++i) levels += ", " + std::to_string(i / 100.0);
  levels += "]";
  e = error_of(dwa, {"navigator.candidates.n_headings=360", "navigator.candidates.hor_levels=" + levels});
  EXPECT_EQ(e.key(), "navigator.candidates.hor_levels");
  EXPECT_TRUE(starts_with(e.problem(), "216002 candidates")) << e.what();
  // The paper's sizes load.
  EXPECT_NO_THROW(load_scenario(kPaper));
}

TEST(InputSizes, FilesThatAreNotRegularOrTooLargeAreRefused) {
  std::string out;
  const fs::path dir = scratch("devzero");
  EXPECT_EQ(shell("timeout 20 " + kSkyherd + " run /dev/zero --out " + dir.string() + " -q", &out), 2) << out;
  EXPECT_TRUE(starts_with(out, "/dev/zero:1:1: (file): /dev/zero is not a regular file")) << out;
  EXPECT_FALSE(fs::exists(dir));
  // 16 MiB + 1 byte of comment.
  const fs::path big = scratch("big") / "big.yaml";
  write(big, "# " + std::string((16u << 20) - 1, 'x'));
  try {
    load_scenario(big.string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "(file)");
    EXPECT_TRUE(contains(e.problem(), "too large")) << e.what();
  }
  // A sweep's base and a sweep file are read the same way.
  const fs::path sweep = scratch("sweep_devzero") / "s.yaml";
  write(sweep, "base: /dev/zero\n");
  try {
    load_sweep(sweep.string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.format(), sweep.string() + ":1:7: base: /dev/zero is not a regular file (the base scenario file, "
                                           "relative to the sweep file of at most 16 MiB)");
  }
  EXPECT_THROW(load_sweep("/dev/zero"), InputError);
  fs::remove_all(big.parent_path());
  fs::remove_all(sweep.parent_path());
}

// ------------------------------------------------------------ 6. what YAML text must not hold

TEST(InputText, ControlCharactersAndInvalidUtf8AreLocated) {
  // Line 2 "dt: 0.06<U+0001>": the character at column 9.
  InputError e = error_of(test::replace_first(kSmall, "dt: 0.06", std::string("dt: 0.06\x01")));
  EXPECT_EQ(e.format(), "bad.yaml:2:9: (yaml): control character U+0001 in the text (UTF-8 text without control "
                        "characters; tabs and line breaks are fine)");
  e = error_of(test::replace_first(kSmall, "seed: 7", std::string("seed: 7\0", 8)));
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 8);
  EXPECT_EQ(e.problem(), "NUL character in the text");
  e = error_of(test::replace_first(kSmall, "seed: 7", "seed: 7 # \xff"));
  EXPECT_EQ(e.column(), 11);
  EXPECT_EQ(e.problem(), "invalid UTF-8 byte 0xFF in the text");
  // An overlong encoding of '/' and a lone continuation byte.
  EXPECT_EQ(error_of(kSmall + "# \xc0\xaf\n").problem(), "invalid UTF-8 byte 0xC0 in the text");
  EXPECT_EQ(error_of(kSmall + "# \x80\n").line(), 11);
  // Valid UTF-8 in a comment is fine; so are tabs and CRLF line ends.
  EXPECT_EQ(scenario_error(kSmall + "# Strömbom\t\r\n"), "");
  // In an override: the column in the override.
  e = error_of(kSmall, {std::string("dt=0.05\x07")});
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.column(), 8);
}

TEST(InputText, TagsThatContradictTheValueAreRefused) {
  InputError e = error_of(test::replace_first(
      kSmall, "navigator: {type: idle, start: [0, 50, 10]}\n",
      "navigator:\n  type: dwa\n  start: [0, 50, 10]\n  critics: {position: {standoff: !!int 1.5}}\n"));
  EXPECT_EQ(e.key(), "navigator.critics.position.standoff");
  EXPECT_EQ(e.problem(), "the tag !!int contradicts the value '1.5'");
  e = error_of(kSmall, {"goal.position=!!map [1, 2, 3]"});
  EXPECT_EQ(e.problem(), "the tag !!map contradicts the value a list of 3");
  e = error_of(kSmall, {"goal.stop_when_all_in=!!bool 1"});
  EXPECT_EQ(e.problem(), "the tag !!bool contradicts the value '1'");
  e = error_of(kSmall, {"dt=!foo 0.06"});
  EXPECT_EQ(e.problem(), "unknown tag !foo");
  // Tags that fit are fine: !!int 2 is an integer, !!float 1 a number.
  EXPECT_EQ(scenario_error(kSmall, {"sheep.count=!!int 2", "dt=!!float 0.06", "goal.deliver=!!bool true"}), "");
}

TEST(InputText, AnOverrideHoldsOneDocument) {
  const InputError e = error_of(kSmall, {"dt=0.05\n---\n0.07"});
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.key(), "(root)");
  EXPECT_EQ(e.problem(), "more than one YAML document");
  EXPECT_EQ(e.column(), 13);  // the second document's value starts at character 13 of the override
}

// yaml-cpp 0.7 loops forever, allocating, on a ',' outside a flow collection
// (its issue #1040; found by fuzz_scenario): a syntax error here.
TEST(InputText, ACommaThatHangsYamlCppIsASyntaxError) {
  InputError e = error_of(",a: 1}\n");
  EXPECT_EQ(e.format(), "bad.yaml:1:1: (yaml): syntax error: unexpected ',' (valid YAML)");
  e = error_of(kSmall + ",\n");
  EXPECT_EQ(e.line(), 11);
  EXPECT_EQ(e.key(), "(yaml)");
  e = error_of(kSmall, {"dt=,"});
  EXPECT_EQ(e.format(), "--set:1:4: dt: cannot parse the value: unexpected ',' (a YAML scalar, [list] or {map})");
  const fs::path f = scratch("comma") / "s.yaml";
  write(f, ",\n");
  EXPECT_THROW(load_sweep(f.string()), InputError);
  fs::remove_all(f.parent_path());
}

// ------------------------------------------------------------ 7. strict numbers in CSVs

TEST(InputCsv, TheAuditReaderRefusesWhatTheStrictRuleRefuses) {
  const fs::path dir = scratch("csv");
  for (const std::string bad : {"+-1", "--1", "0x10", "1.5.2", " ", "1e", "+", "1,0"}) {
    SCOPED_TRACE(bad);
    const std::string field = bad == "1,0" ? "\"1,0\"" : bad;
    write(dir / "t.csv", "t,agent,x,y,z\n0,0," + field + ",2,3\n");
    try {
      TrajectoryReader r((dir / "t.csv").string());
      double t = 0;
      std::vector<AgentSample> agents;
      while (r.next(&t, &agents)) {
      }
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), 2) << e.what();
    }
  }
  write(dir / "t.csv", "t,agent,x,y,z\n0,0,+-1,2,3\n");
  try {
    TrajectoryReader r((dir / "t.csv").string());
    double t = 0;
    std::vector<AgentSample> agents;
    r.next(&t, &agents);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.format(), (dir / "t.csv").string() + ":2: column x: '+-1' is not a number");
  }
  // What the writer writes reads back, signs and exponents included.
  write(dir / "t.csv", "t,agent,x,y,z\n0,0,-1.5e-3,+2,.5\n");
  TrajectoryReader r((dir / "t.csv").string());
  double t = 0;
  std::vector<AgentSample> agents;
  ASSERT_TRUE(r.next(&t, &agents));
  EXPECT_EQ(agents[0].p_m, Vec3(-1.5e-3, 2, 0.5));
  fs::remove_all(dir);
}

TEST(InputCsv, TheRenderReaderUsesTheSameRule) {
  const fs::path dir = scratch("csv_render");
  const std::string h = "step,t,agent,role,x,y,z,vx,vy,vz,ax,ay,az\n";
  write(dir / "trajectory.csv", h + "0,0,0,sheep,+-1,0,10,0,0,0,0,0,0\n");
  try {
    read_trajectory((dir / "trajectory.csv").string(), 1, [](const Sample&) {});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.format(), (dir / "trajectory.csv").string() + ":2: bad x '+-1'");
  }
  write(dir / "trajectory.csv", h + "0,0,0,sheep,nan,0,10,0,0,0,0,0,0\n");
  EXPECT_THROW(read_trajectory((dir / "trajectory.csv").string(), 1, [](const Sample&) {}), InputError);
  write(dir / "trajectory.csv", h + "0,0,+0,sheep,1,0,10,0,0,0,0,0,0\n");
  int samples = 0;
  read_trajectory((dir / "trajectory.csv").string(), 1, [&](const Sample& s) {
    ++samples;
    EXPECT_EQ(s.p_m[0], Vec3(1, 0, 10));
  });
  EXPECT_EQ(samples, 1);
  fs::remove_all(dir);
}

TEST(InputCsv, AFileWithoutLineBreaksIsRefusedNotReadIntoMemory) {
  std::string out;
  const fs::path dir = scratch("audit_devzero");
  EXPECT_EQ(shell("timeout 60 " + kSkyherd + " audit /dev/zero --r-indiv 0.25 --r-safe 0.75 --out " + dir.string(), &out), 2)
      << out;
  EXPECT_TRUE(contains(out, "/dev/zero:1: line longer than 16 MiB")) << out;
}

// ------------------------------------------------------------ 8. seeds

TEST(InputSeeds, ScenarioAndSweepSeedsAreDecimal64BitIntegers) {
  for (const std::string bad : {"-1", "18446744073709551616", "0x10", "", "1.5", "1e3", "\"5\"", "+-1"}) {
    SCOPED_TRACE(bad);
    EXPECT_EQ(error_of(kSmall, {"seed=" + bad}).key(), "seed");
    const fs::path f = scratch("seeds") / "s.yaml";
    for (const std::string& body : {"seed: " + bad + "\n", "seeds: [" + bad + "]\n"}) {
      write(f, "base: " + kPaper + "\n" + body);
      try {
        load_sweep(f.string());
        ADD_FAILURE() << body;
      } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 2) << e.what();
      }
    }
    fs::remove_all(f.parent_path());
  }
  EXPECT_EQ(parse_scenario(kSmall, "s.yaml", {"seed=18446744073709551615"}).seed, 18446744073709551615ULL);
}

// ------------------------------------------------------------ 9. messages

TEST(InputMessages, LongValuesAreCut) {
  const std::string number = "1" + std::string(100000, '0');
  const InputError e = error_of(kSmall, {"dt=" + number});
  EXPECT_EQ(e.problem(), "1" + std::string(59, '0') + "... (100001 characters) is outside the range of a double");
  EXPECT_LT(std::string(e.what()).size(), 200u);
  // A key too.
  const std::string key(5000, 'k');
  EXPECT_LT(std::string(error_of(kSmall + key + ": 1\n").what()).size(), 300u);
  // Control characters in an echoed value are escaped (a CSV field).
  EXPECT_EQ(excerpt("a\x01" "b"), "a\\x01b");
  EXPECT_EQ(excerpt(std::string(61, 'x')), std::string(60, 'x') + "... (61 characters)");
}

TEST(InputMessages, TooDeepSaysSo) {
  const InputError e = error_of("a: " + std::string(3000, '[') + std::string(3000, ']') + "\n");
  EXPECT_EQ(e.key(), "(yaml)");
  EXPECT_TRUE(contains(e.problem(), "nested 500 levels deep, too deep")) << e.what();  // yaml-cpp's limit
  EXPECT_FALSE(contains(e.what(), "bad file")) << e.what();
}

TEST(InputMessages, AnErrorInsideAnAliasPointsAtTheAliasedNode) {
  // The anchored value -5 is on line 13; the alias that uses it where it is
  // out of range on line 14.
  const std::string text = kSmall +
                           "render:\n"
                           "  orbit:\n"
                           "    height: &h -5\n"
                           "    radius: *h\n";
  const InputError e = error_of(text);
  EXPECT_EQ(e.key(), "render.orbit.radius");
  EXPECT_EQ(e.line(), 13) << e.what();
  EXPECT_EQ(e.problem(), "-5 is out of range");
  // In a sweep, inside an aliased map: the line of the offending node.
  const fs::path f = scratch("alias") / "s.yaml";
  write(f, "base: " + kPaper +
               "\n"
               "set:\n"
               "  navigator.limits: &l\n"
               "    v_max_hor: 2\n"
               "    v_max_up: -1\n"
               "axes:\n"
               "  sheep.limits: [*l]\n");
  try {
    load_sweep(f.string());
    ADD_FAILURE();
  } catch (const InputError& e2) {
    EXPECT_EQ(e2.line(), 5) << e2.what();
    EXPECT_EQ(e2.key(), "set.navigator.limits");
  }
  // A list that holds itself is refused, not followed forever.
  write(f, "base: " + kPaper + "\naxes:\n  goal.position: [&a [*a]]\n");
  EXPECT_THROW(load_sweep(f.string()), InputError);
  fs::remove_all(f.parent_path());
}

}  // namespace
}  // namespace skyherd
