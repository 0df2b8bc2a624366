#pragma once
// Rendering one run: records in (FrameDataBuilder), frames out (video and/or
// PNG files). Used the same way by a live run and by `skyherd render`:
//
//   RunRenderer r(info, settings, outputs);   // starts ffmpeg
//   ... feed r.builder() (frame_data.hpp) ...
//   r.finish();                               // last frame, closes the outputs
//
// render_recorded_run() is the `skyherd render` case: it feeds the builder
// from a run directory (run_reader.hpp).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "render/frame_data.hpp"
#include "render/image.hpp"
#include "render/render_settings.hpp"
#include "render/scene.hpp"

namespace skyherd {

class RenderBackend;
class FrameSink;

struct RenderOutputs {
  std::string video_path;  // "": no video
  std::string frames_dir;  // "": no PNG frames
  std::string ffmpeg = "ffmpeg";
  bool rgba_pipe = false;  // feed ffmpeg RGBA instead of YUV 4:2:0 (frame_sink.hpp, PipeFormat)
  // A single still: the first frame at or after still_at_s written as this
  // PNG ("" = none). Other frames are then only drawn if another output wants them.
  std::string still_path;
  double still_at_s = 0;
  // Called with every frame's data and pixels (tests, benchmarks).
  std::function<void(const FrameData&, const ImageView&)> on_frame;
};

struct RenderStats {
  std::int64_t frames = 0;     // frames made (video length)
  std::int64_t drawn = 0;      // frames drawn (all of them unless only a still was asked)
  double seconds = 0;  // wall time from construction to finish()
  std::string backend;  // back end description
};

class RunRenderer {
 public:
  // Throws RenderError (ffmpeg missing, no GL context) and InputError (bad settings).
  RunRenderer(const SceneInfo& info, const RenderSettings& rs, const RenderOutputs& out);
  ~RunRenderer();
  RunRenderer(const RunRenderer&) = delete;
  RunRenderer& operator=(const RunRenderer&) = delete;

  FrameDataBuilder& builder() { return builder_; }
  // Emits the last frame and closes the outputs. Throws RenderError, and
  // InputError when a still was asked for after the run's end.
  RenderStats finish();

 private:
  void on_frame(const FrameData& f);

  SceneInfo info_;
  RenderSettings rs_;
  RenderOutputs out_;
  bool have_framing_ = false;
  SceneFraming framing_;
  std::unique_ptr<RenderBackend> backend_;
  std::unique_ptr<FrameSink> video_, frames_;
  FrameDataBuilder builder_;
  double t0_ = 0;
  bool finished_ = false;
  bool still_written_ = false;
  std::int64_t drawn_ = 0;
};

// Renders a recorded run directory (trajectory.csv, clusters.csv,
// predicted_paths.csv, events.csv). Throws InputError, RenderError.
RenderStats render_recorded_run(const std::string& run_dir, const SceneInfo& info, const RenderSettings& rs,
                                const RenderOutputs& out);

}  // namespace skyherd
