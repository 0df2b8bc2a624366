#pragma once
// The live video of a run (skyherd run --video / --frames): a recorder that
// feeds the renderer (render/run_renderer.hpp) the same records the run's
// files hold, in the same order, so the frames equal those of
// `skyherd render` on the finished run directory, bit for bit: the replans
// (clusters.csv, predicted_paths.csv), the mode changes and contact begins
// (events.csv) and the samples (trajectory.csv).
//
// Never throws: a failure (ffmpeg missing or dying, no GL context) stops the
// rendering and is kept; error() gives its message after finish() ("" when
// all went well). The partial video is removed, and so is the frames
// directory when this recorder created it. The simulation and its data files
// are not affected by it.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "render/frame_data.hpp"
#include "render/image.hpp"
#include "render/render_settings.hpp"
#include "sim/recorder.hpp"

namespace skyherd {

class RunRenderer;

class VideoRecorder : public Recorder {
 public:
  VideoRecorder(const Scenario& s, const RenderSettings& rs, const std::string& video_path,
                const std::string& frames_dir = "", const std::string& ffmpeg = "ffmpeg");
  ~VideoRecorder() override;
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  void record(const StepRecord& r) override;
  void finish(const RunOutcome& outcome) override;

  const std::string& error() const { return error_; }
  bool ok() const { return error_.empty(); }
  std::int64_t frames() const { return frames_; }
  // Tests: called with every frame's data and pixels.
  void set_frame_callback(std::function<void(const FrameData&, const ImageView&)> f);

 private:
  template <class F>
  void guarded(F&& f);

  std::unique_ptr<RunRenderer> renderer_;
  std::function<void(const FrameData&, const ImageView&)> callback_;
  std::string error_;
  std::string frames_dir_;
  bool frames_dir_existed_ = false;  // not ours to remove on a failure
  bool finished_ = false;
  std::int64_t frames_ = 0;
};

}  // namespace skyherd
