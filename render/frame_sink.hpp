#pragma once
// Where frames go: PNG files (libpng) or an H.264 MP4 made by an ffmpeg
// process that reads raw RGBA frames on its stdin (no temporary images).
#include <cstdint>
#include <memory>
#include <string>

#include "render/image.hpp"

namespace skyherd {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Takes one frame (copied: the image may change once write returns).
  virtual void write(const ImageView& frame) = 0;
  // Finishes the output; throws RenderError if it failed. Idempotent.
  virtual void close() = 0;
};

// frames/000000.png, frames/000001.png, ... (directory created if needed).
class PngSequenceSink : public FrameSink {
 public:
  explicit PngSequenceSink(const std::string& dir, int compression = 1);
  void write(const ImageView& frame) override;
  void close() override {}
  std::int64_t count() const { return count_; }
  static std::string file_name(std::int64_t index);  // "000042.png"

 private:
  std::string dir_;
  int compression_;
  std::int64_t count_ = 0;
};

// What travels on ffmpeg's stdin. Yuv420 (default): the sink converts each
// frame to BT.709 limited-range YUV 4:2:0 itself, on its writer thread, so
// the pipe carries 1.5 instead of 4 bytes per pixel and ffmpeg only encodes
// (about a third less CPU per frame on two cores, docs/render.md). Rgba: raw
// RGBA frames, converted by ffmpeg's swscale to the same colours.
enum class PipeFormat { Yuv420, Rgba };

// RGBA (rows top to bottom) to planar YUV 4:2:0, BT.709 limited range
// (Y 16..235, Cb/Cr 16..240; chroma from each 2x2 block's mean). Even
// width and height. out: w*h + 2*(w/2)*(h/2) bytes.
void rgba_to_yuv420_bt709(const std::uint8_t* rgba, int width, int height, std::uint8_t* out);

struct VideoOptions {
  std::string path;               // output .mp4
  int width = 0, height = 0;      // even
  int fps = 30;
  std::string ffmpeg = "ffmpeg";  // program: searched on PATH unless it has a '/'
  std::string preset = "veryfast";
  int crf = 23;
  PipeFormat pipe = PipeFormat::Yuv420;
};

// The ffmpeg command line the sink runs (for docs and messages).
std::string ffmpeg_command_line(const VideoOptions& o);

// The full path of an executable found on PATH (or the name itself when it
// has a '/' and is executable); "" when there is none.
std::string find_executable(const std::string& name);

// "ffmpeg not found on PATH: ..." with how to install it.
std::string missing_ffmpeg_message(const std::string& program);

// Runs ffmpeg; a writer thread feeds it so rendering and encoding overlap.
// The constructor throws RenderError when ffmpeg is missing or does not
// start; write() and close() throw RenderError (with ffmpeg's own message)
// when it fails. Destroyed without close(): ffmpeg is stopped and the
// partial file removed.
class FfmpegVideoSink : public FrameSink {
 public:
  explicit FfmpegVideoSink(const VideoOptions& o);
  ~FfmpegVideoSink() override;
  FfmpegVideoSink(const FfmpegVideoSink&) = delete;
  FfmpegVideoSink& operator=(const FfmpegVideoSink&) = delete;

  void write(const ImageView& frame) override;
  void close() override;
  std::int64_t count() const { return count_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::int64_t count_ = 0;
};

}  // namespace skyherd
