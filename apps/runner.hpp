#pragma once
// skyherd run: simulate a scenario and write its run directory
// (scenario.yaml, trajectory.csv, events.csv, summary.json).
#include <string>
#include <vector>

#include "core/scenario.hpp"

namespace skyherd {

struct RunOptions {
  std::string out_dir;
  bool progress = false;  // progress line on stderr
  bool video = false;     // render DIR/video.mp4 while running (skyherd run --video)
  bool frames = false;    // render DIR/frames/NNNNNN.png while running (--frames)
  std::vector<std::string> render_sets;  // render.key=value for the video
};

struct RunSummary {
  bool success = false;
  double completion_time_s = -1;  // < 0: never reached
  std::int64_t steps = 0;
  int sheep_in_goal = 0;
  std::string summary_json;  // the text written to summary.json
};

// Throws NonFiniteError (no run directory is left) or std::runtime_error.
RunSummary run_scenario(const Scenario& s, const RunOptions& opt);

}  // namespace skyherd
