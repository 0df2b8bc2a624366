#pragma once
// `skyherd render RUN_DIR` and what `skyherd run --video` needs: the glue
// between the run (Scenario, WorldState, NavigatorStatus, ContactLog) and the
// renderer's plain records (render/frame_data.hpp). The renderer never sees
// simulation types; this file is the only place they meet.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/navigator.hpp"
#include "core/scenario.hpp"
#include "core/state.hpp"
#include "engine/physics_world.hpp"
#include "render/frame_data.hpp"
#include "render/image.hpp"
#include "render/render_settings.hpp"

namespace skyherd {

class RunRenderer;

// The renderer's view of a scenario.
SceneInfo scene_info_of(const Scenario& s);

// The render settings of a run: the scenario's `render:` block (s.render)
// with `render.key=value` assignments applied in order, then checked.
// Throws InputError.
RenderSettings render_settings_for(const Scenario& s, const std::vector<std::string>& render_sets);

// --- skyherd render RUN_DIR ------------------------------------------------

struct RenderCommandArgs {
  std::string run_dir;
  std::string out_dir;                // --out: a new directory for the outputs ("": RUN_DIR itself)
  bool overwrite = false;             // replace earlier outputs (same names in RUN_DIR, or --out's)
  std::optional<std::string> camera;  // fixed | follow | orbit (same as --set render.camera=...)
  std::vector<std::string> sets;      // render.key=value, repeatable
  bool frames = false;                // also RUN_DIR/frames/NNNNNN.png
  std::string out_name = "video";     // RUN_DIR/NAME.mp4 (frames: RUN_DIR/NAME_frames/ unless NAME is video)
  bool video = true;                  // false: --no-video
  bool plots = true;                  // false: --no-plots
  std::optional<double> still_s;      // --still T: only RUN_DIR/NAME.png, the frame at T seconds
  bool quiet = false;
};

// Renders a recorded run: the video (and frames) from its trajectory.csv and
// scenario.yaml (its render: block, then --camera and --set render.k=v), and
// the figures, into RUN_DIR or (--out) a new directory. Lists what it wrote on
// stderr. Throws InputError (bad arguments or run files, nothing to render,
// earlier outputs without --overwrite, a refused --out: exit 2), RenderError
// (ffmpeg or gnuplot missing or failing, no GL context: exit 4; the run's
// files are untouched and no partial output is left) and WriteError (exit 5).
int run_render_command(const RenderCommandArgs& args);

// --- after a run -------------------------------------------------------------

struct RenderRunOptions {
  RenderSettings settings;
  std::string out_dir;                 // where the outputs go ("": the run directory)
  bool video = false;                  // render RUN_DIR/<video_name> from the recorded run
  bool frames = false;                 // RUN_DIR/<frames_dir>/NNNNNN.png
  bool plots = true;                   // the four figures
  std::string video_name = "video.mp4";
  std::string frames_dir = "frames";
  std::optional<double> still_s;       // one PNG at this simulated time ...
  std::string still_name = "still.png";  // ... named so
  bool progress = false;               // progress line on stderr
  std::string ffmpeg = "ffmpeg";       // program, searched on PATH unless it has a '/'
};

// Renders the outputs of a finished run directory into opt.out_dir (default:
// the run directory). Returns the files written.
// Throws InputError / RenderError; the run's data files are never touched.
// The video, frames and still are written under temporary names and renamed
// into place only when all are complete: on a failure none of them is (an
// earlier one of the same name stays as it was). The figures are drawn even
// when the video failed; the RenderError then comes after them.
std::vector<std::string> render_run_outputs(const std::string& run_dir, const Scenario& s,
                                            const RenderRunOptions& opt);

}  // namespace skyherd
