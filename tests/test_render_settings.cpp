// The scenario's render: block (core/render_settings.hpp, the render.* rows of
// scenarios/schema.cpp): load-time checks with FILE:LINE:COL, defaults, the
// round trip through to_yaml, the same keys and ranges as `skyherd render
// --set render.k=v`; `skyherd render` starting from the run directory's
// scenario.yaml; a failing or missing ffmpeg: exit status 4 after every data
// file is written, no partial video or frames left.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "apps/render_command.hpp"
#include "apps/runner.hpp"
#include "core/errors.hpp"
#include "core/render_settings.hpp"
#include "render/frame_sink.hpp"
#include "render/render_settings.hpp"
#include "scenarios/scenario_io.hpp"

namespace fs = std::filesystem;

#include "tests/test_support.hpp"

namespace skyherd {
namespace {

const std::string kPaper = std::string(SKYHERD_SOURCE_DIR) + "/scenarios/paper_dispersed.yaml";
const std::string kSkyherd = SKYHERD_BINARY;

fs::path scratch(const std::string& name) { return test::scratch_path("rset", name); }
using test::read_text;
using test::shell;
using test::contains;
using test::starts_with;




// A small valid scenario with a render: block. Lines:
//  1 seed   4 goal     7 placement   10 navigator  13   width
//  2 dt     5 sheep:   8   type      11 render:    14   height
//  3 dur.   6  count   9   positions 12   camera
const std::string kWithRender = test::kTwoSheepIdle +
    "render:\n"
    "  camera: fixed\n"
    "  width: 640\n"
    "  height: 360\n";

// kWithRender without its render: block.
std::string without_render() { return kWithRender.substr(0, kWithRender.find("render:\n")); }

std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  return test::replace_first(text, from, to);
}
std::string load_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return test::scenario_error(text, overrides);
}
using test::expect_same_render;

// ------------------------------------------------------------ loading

TEST(ScenarioRender, BlockIsRead) {
  const Scenario s = parse_scenario(kWithRender, "ok.yaml");
  EXPECT_EQ(s.render.camera, CameraType::Fixed);
  EXPECT_EQ(s.render.width, 640);
  EXPECT_EQ(s.render.height, 360);
  EXPECT_EQ(s.render.fps, 30);  // not given: the default
}

TEST(ScenarioRender, OddWidthIsALoadErrorAtItsLine) {
  const std::string msg = load_error(replaced(kWithRender, "width: 640", "width: 641"));
  // Line 13, the value after "  width: " (column 10).
  EXPECT_TRUE(starts_with(msg, "bad.yaml:13:10: render.width: 641 ")) << msg;
  EXPECT_TRUE(contains(msg, "odd")) << msg;
  EXPECT_TRUE(contains(msg, "(an even integer from 16 to 7680, in px")) << msg;
}

TEST(ScenarioRender, OddHeightInAFileNamesTheFile) {
  const fs::path dir = scratch("odd_file");
  fs::create_directories(dir);
  const fs::path file = dir / "odd.yaml";
  std::ofstream(file) << replaced(kWithRender, "height: 360", "height: 359");
  std::string msg;
  try {
    load_scenario(file.string());
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_TRUE(starts_with(msg, file.string() + ":14:11: render.height: 359 ")) << msg;
  EXPECT_TRUE(contains(msg, "even")) << msg;
  fs::remove_all(dir);
}

TEST(ScenarioRender, OddSizeByOverrideAndBadValues) {
  // "render.height=719": the value starts at column 15 of the override.
  std::string msg = load_error(kWithRender, {"seed=3", "render.height=719"});
  EXPECT_TRUE(starts_with(msg, "--set:2:15: render.height: 719 ")) << msg;
  EXPECT_TRUE(contains(msg, "even")) << msg;
  // An override making an odd file value even again is fine: checked after all overrides.
  EXPECT_EQ(load_error(replaced(kWithRender, "width: 640", "width: 641"), {"render.width=642"}), "");
  // Positive and in range: checked as the value is read.
  msg = load_error(kWithRender, {"render.width=0"});
  EXPECT_TRUE(starts_with(msg, "--set:1:14: render.width: 0 is out of range (an integer from 16 to 7680")) << msg;
  msg = load_error(kWithRender, {"render.height=-2"});
  EXPECT_TRUE(starts_with(msg, "--set:1:15: render.height: -2 is out of range")) << msg;
  msg = load_error(replaced(kWithRender, "camera: fixed", "camera: drone"));
  EXPECT_TRUE(starts_with(msg, "bad.yaml:12:11: render.camera: 'drone' is not allowed")) << msg;
  EXPECT_TRUE(contains(msg, "fixed, follow, orbit")) << msg;
  msg = load_error(kWithRender, {"render.playback=0"});
  EXPECT_TRUE(starts_with(msg, "--set:1:17: render.playback: 0 is out of range")) << msg;
  msg = load_error(kWithRender, {"render.fps=29.97"});
  EXPECT_TRUE(starts_with(msg, "--set:1:12: render.fps: expected an integer")) << msg;
  msg = load_error(replaced(kWithRender, "  width: 640\n", "  widht: 640\n"));
  EXPECT_TRUE(starts_with(msg, "bad.yaml:13:3: render.widht: unknown key (did you mean 'width'?)")) << msg;
}

TEST(ScenarioRender, DefaultsAreTheRenderSettingsDefaults) {
  const Scenario s = parse_scenario(without_render(), "plain.yaml");
  expect_same_render(s.render, RenderSettings{});
  // The values docs/render.md states.
  EXPECT_EQ(s.render.camera, CameraType::Follow);
  EXPECT_EQ(s.render.width, 1280);
  EXPECT_EQ(s.render.height, 720);
  EXPECT_EQ(s.render.fps, 30);
  EXPECT_EQ(s.render.playback, 4);
  // The paper file writes the block out with the same values.
  expect_same_render(load_scenario(kPaper).render, RenderSettings{});
}

TEST(ScenarioRender, BlockRoundTripsThroughTheWriterAndTheLoader) {
  const std::string block =
      "render:\n"
      "  camera: orbit\n"
      "  width: 642\n"
      "  height: 362\n"
      "  fps: 24\n"
      "  playback: 2.5\n"
      "  fov: 60.125\n"
      "  azimuth: -30.5\n"
      "  elevation: 12\n"
      "  fixed: {position: [1, 2, 3], look_at: [4.5, -5, 6]}\n"
      "  follow: {distance: 7.25}\n"
      "  orbit: {center: [0, -50, 20], radius: 33, height: -5, period: 0.1}\n"
      "  trail: 0\n"
      "  halos: true\n"
      "  sensing_halo: true\n"
      "  path: false\n"
      "  drop_lines: false\n"
      "  overlay: false\n"
      "  grid: 5\n"
      "  min_pixel_radius: 0\n";
  const Scenario a = parse_scenario(without_render() + block, "a.yaml");
  RenderSettings want;
  want.camera = CameraType::Orbit;
  want.width = 642;
  want.height = 362;
  want.fps = 24;
  want.playback = 2.5;
  want.fov_deg = 60.125;
  want.azimuth_deg = -30.5;
  want.elevation_deg = 12;
  want.fixed_position_m = Vec3(1, 2, 3);
  want.fixed_look_at_m = Vec3(4.5, -5, 6);
  want.follow_distance_m = 7.25;
  want.orbit_center_m = Vec3(0, -50, 20);
  want.orbit_radius_m = 33;
  want.orbit_height_m = -5;
  want.orbit_period_s = 0.1;
  want.trail_s = 0;
  want.halos = true;
  want.sensing_halo = true;
  want.path = false;
  want.drop_lines = false;
  want.overlay = false;
  want.grid_m = 5;
  want.min_pixel_radius = 0;
  expect_same_render(a.render, want);
  const std::string yaml = to_yaml(a);
  EXPECT_TRUE(contains(yaml, "\nrender:\n  camera: orbit  #")) << yaml;
  EXPECT_TRUE(contains(yaml, "\n  orbit:\n    center: [0, -50, 20]  #")) << yaml;
  const Scenario b = parse_scenario(yaml, "written.yaml");
  expect_same_render(b.render, want);
  EXPECT_EQ(to_yaml(b), yaml);
}

// ------------------------------------------------------------ skyherd render RUN_DIR

TEST(RenderCommand, CameraFromTheRunDirectoryAndSetOverridesIt) {
  const fs::path dir = scratch("camera");
  {
    const Scenario s = load_scenario(
        kPaper, {"duration=2", "render.camera=orbit", "render.width=96", "render.height=64", "render.fps=10"});
    RunOptions ro;
    ro.out_dir = dir.string();
    run_scenario(s, ro);
  }
  // The run directory's scenario.yaml holds the block...
  const Scenario r = load_scenario((dir / "scenario.yaml").string());
  EXPECT_EQ(r.render.camera, CameraType::Orbit);
  EXPECT_EQ(r.render.width, 96);
  // ... render_settings_for starts from it and applies the assignments over it.
  const RenderSettings from_file = render_settings_for(r, {});
  EXPECT_EQ(from_file.camera, CameraType::Orbit);
  EXPECT_EQ(from_file.width, 96);
  EXPECT_EQ(from_file.fps, 10);
  const RenderSettings overridden = render_settings_for(r, {"render.camera=fixed", "render.fps=12"});
  EXPECT_EQ(overridden.camera, CameraType::Fixed);
  EXPECT_EQ(overridden.fps, 12);
  EXPECT_EQ(overridden.width, 96);   // kept from the file
  EXPECT_EQ(overridden.height, 64);
  EXPECT_THROW(render_settings_for(r, {"render.width=97"}), InputError);

  // Through the CLI: stills at t = 1 s with the file's camera, and with each camera named.
  const std::string cmd = kSkyherd + " render " + dir.string() + " -q --still 1";
  std::string out;
  ASSERT_EQ(shell(cmd + " --out-name from_file", &out), 0) << out;
  EXPECT_TRUE(contains(out, "96x64")) << out;
  EXPECT_TRUE(contains(out, "orbit camera")) << out;
  ASSERT_EQ(shell(cmd + " --out-name orbit --set render.camera=orbit", &out), 0) << out;
  ASSERT_EQ(shell(cmd + " --out-name follow --set render.camera=follow", &out), 0) << out;
  EXPECT_TRUE(contains(out, "follow camera")) << out;
  ASSERT_EQ(shell(cmd + " --out-name follow2 --camera follow", &out), 0) << out;
  const std::string from_file_png = read_text(dir / "from_file.png");
  ASSERT_FALSE(from_file_png.empty());
  EXPECT_EQ(from_file_png, read_text(dir / "orbit.png")) << "the file's camera (orbit) was not used";
  EXPECT_NE(from_file_png, read_text(dir / "follow.png")) << "--set render.camera=follow had no effect";
  EXPECT_EQ(read_text(dir / "follow.png"), read_text(dir / "follow2.png"));
  // Nothing but render.* may be set on a recorded run; a still after the run's end is bad input.
  EXPECT_EQ(shell(cmd + " --set sheep.count=3", &out), 2) << out;
  EXPECT_EQ(shell(kSkyherd + " render " + dir.string() + " -q --still 50", &out), 2) << out;
  EXPECT_TRUE(contains(out, "no frame at or after t = 50 s")) << out;
  EXPECT_FALSE(fs::exists(dir / "still.png"));
  fs::remove_all(dir);
}

TEST(RenderCli, OddWidthOnRunIsBadInputBeforeAnythingRuns) {
  const fs::path dir = scratch("odd_run");
  std::string out;
  EXPECT_EQ(shell(kSkyherd + " run " + kPaper + " --out " + dir.string() + " -q --video --set render.width=641", &out),
            2);
  EXPECT_TRUE(starts_with(out, "--set:1:14: render.width: 641 ")) << out;
  EXPECT_FALSE(fs::exists(dir));
}

// ------------------------------------------------------------ ffmpeg failing or missing

// A directory holding an executable `ffmpeg` that writes a few bytes into its
// output file (the last argument), then fails: at once (`at_once`, without
// reading a frame) or after reading every frame (as when the disk fills up
// at the end).
fs::path fake_ffmpeg_dir(const std::string& name, bool at_once) {
  const fs::path dir = scratch(name);
  fs::create_directories(dir);
  std::ofstream f(dir / "ffmpeg");
  f << "#!/bin/sh\n"
    << (at_once ? "" : "cat >/dev/null\n")
    << "for a; do out=$a; done\n"
       "printf 'partial video' > \"$out\"\n"
       "echo 'fake ffmpeg: no space left on device' >&2\n"
       "exit 1\n";
  f.close();
  fs::permissions(dir / "ffmpeg", fs::perms::owner_all);
  return dir;
}

// Hidden temporaries (".NAME.tmp-PID...") left in dir.
std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (contains(e.path().filename().string(), ".tmp-")) out.push_back(e.path().filename().string());
  return out;
}

// The data files of a run directory are complete: the summary parses, the
// trajectory has one row per agent per step, the events end with a newline.
void expect_complete_run(const fs::path& dir, int n_agents) {
  for (const char* f : {"scenario.yaml", "trajectory.csv", "events.csv", "summary.json", "clusters.csv",
                        "predicted_paths.csv"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const auto j = nlohmann::json::parse(read_text(dir / "summary.json"));
  const long steps = j["steps"].get<long>();
  EXPECT_GT(steps, 0);
  const std::string traj = read_text(dir / "trajectory.csv");
  EXPECT_EQ(std::count(traj.begin(), traj.end(), '\n') - 1, (steps + 1) * n_agents);
  const std::string events = read_text(dir / "events.csv");
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back(), '\n');
  EXPECT_NO_THROW(load_scenario((dir / "scenario.yaml").string()));
}

TEST(RenderCli, FailingFfmpegDuringARunExits4AfterTheDataFiles) {
  for (const bool at_once : {true, false}) {
    SCOPED_TRACE(at_once ? "ffmpeg fails at once" : "ffmpeg fails at the end");
    const fs::path bin = fake_ffmpeg_dir(at_once ? "ffbin_once" : "ffbin_end", at_once);
    const fs::path parent = scratch("failing_run");
    const fs::path dir = parent / "run";
    fs::create_directories(parent);
    std::string out;
    const int rc = shell("PATH=" + bin.string() + ":$PATH " + kSkyherd + " run " + kPaper + " --out " +
                             dir.string() +
                             " -q --video --frames --set duration=2 --set render.width=64 --set render.height=48 "
                             "--set render.fps=5",
                         &out);
    EXPECT_EQ(rc, 4) << out;
    EXPECT_TRUE(contains(out, "video and frames not written")) << out;
    EXPECT_TRUE(contains(out, "fake ffmpeg: no space left on device")) << out;
    EXPECT_TRUE(contains(out, dir.string() + "/video.mp4")) << "names the video where it would be: " << out;
    // The summary went to stdout before the error.
    EXPECT_LT(out.find("\"steps\""), out.find("not written")) << out;
    expect_complete_run(dir, 15);
    EXPECT_FALSE(fs::exists(dir / "video.mp4")) << "partial video left";
    EXPECT_FALSE(fs::exists(dir / "frames")) << "partial frames left";
    EXPECT_TRUE(leftovers(parent).empty());
    fs::remove_all(parent);
    fs::remove_all(bin);
  }
}

TEST(RenderCli, FailingOrMissingFfmpegOnRenderExits4AndLeavesNothingPartial) {
  const fs::path dir = scratch("failing_render");
  {
    const Scenario s =
        load_scenario(kPaper, {"duration=2", "render.width=64", "render.height=48", "render.fps=5"});
    RunOptions ro;
    ro.out_dir = dir.string();
    run_scenario(s, ro);
  }
  std::map<std::string, std::string> data;  // file name -> contents
  for (const auto& e : fs::directory_iterator(dir)) data[e.path().filename().string()] = read_text(e.path());
  ASSERT_TRUE(data.count("trajectory.csv"));
  // An earlier video of the same name, if ffmpeg is here to make one.
  const bool have_ffmpeg = !find_executable("ffmpeg").empty();
  std::string out, earlier;
  if (have_ffmpeg) {
    ASSERT_EQ(shell(kSkyherd + " render " + dir.string() + " -q --no-plots", &out), 0) << out;
    earlier = read_text(dir / "video.mp4");
    ASSERT_FALSE(earlier.empty());
  } else {
    std::cout << "[ INFO     ] ffmpeg not found on PATH: the earlier-video part is skipped\n";
  }
  const fs::path bin = fake_ffmpeg_dir("ffbin_render", false);
  EXPECT_EQ(shell("PATH=" + bin.string() + ":$PATH " + kSkyherd + " render " + dir.string() +
                      " -q --no-plots --frames --camera orbit --overwrite",
                  &out),
            4)
      << out;
  EXPECT_TRUE(contains(out, "fake ffmpeg: no space left on device")) << out;
  EXPECT_TRUE(contains(out, dir.string() + "/video.mp4")) << out;
  EXPECT_TRUE(leftovers(dir).empty()) << leftovers(dir).front();
  EXPECT_FALSE(fs::exists(dir / "frames"));
  if (have_ffmpeg) {
    EXPECT_EQ(read_text(dir / "video.mp4"), earlier) << "the earlier video was changed";
  } else {
    EXPECT_FALSE(fs::exists(dir / "video.mp4"));
  }
  // No ffmpeg at all (an empty PATH: the binary is called by its full path).
  const fs::path empty = scratch("empty_path");
  fs::create_directories(empty);
  EXPECT_EQ(shell("PATH=" + empty.string() + " " + kSkyherd + " render " + dir.string() +
                      " -q --no-plots --out-name other",
                  &out),
            4)
      << out;
  EXPECT_TRUE(contains(out, "ffmpeg not found on PATH")) << out;
  EXPECT_TRUE(contains(out, "apt-get install ffmpeg")) << out;
  EXPECT_FALSE(fs::exists(dir / "other.mp4"));
  EXPECT_TRUE(leftovers(dir).empty());
  // The run's files are as they were (plus the earlier video).
  std::map<std::string, std::string> now;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != "video.mp4") now[e.path().filename().string()] = read_text(e.path());
  EXPECT_TRUE(now == data) << "the run directory changed";
  fs::remove_all(empty);
  fs::remove_all(bin);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace skyherd
