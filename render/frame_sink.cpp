#include "render/frame_sink.hpp"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "render/png_writer.hpp"
#include "render/render_error.hpp"

extern char** environ;

namespace skyherd {

// ---------------------------------------------------------------- PNG frames

PngSequenceSink::PngSequenceSink(const std::string& dir, int compression) : dir_(dir), compression_(compression) {
  if (::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST)
    throw RenderError("cannot create " + dir + ": " + std::strerror(errno));
}

std::string PngSequenceSink::file_name(std::int64_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06lld.png", static_cast<long long>(index));
  return buf;
}

void PngSequenceSink::write(const ImageView& frame) {
  write_png(dir_ + "/" + file_name(count_), frame, compression_);
  ++count_;
}

// ---------------------------------------------------------------- ffmpeg

std::string find_executable(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const std::string full = (dir.empty() ? "." : dir) + "/" + name;
    struct stat st {};
    if (::stat(full.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(full.c_str(), X_OK) == 0) return full;
  }
  return "";
}

std::string missing_ffmpeg_message(const std::string& program) {
  return program + " not found on PATH: the MP4 video is made by piping frames into ffmpeg. Install it "
                   "(Debian/Ubuntu: sudo apt-get install ffmpeg, or scripts/install-deps.sh) or render "
                   "without a video";
}

void rgba_to_yuv420_bt709(const std::uint8_t* rgba, int w, int h, std::uint8_t* out) {
  // Fixed point, 16 fractional bits: Y = 16 + 219/255 (0.2126 R + 0.7152 G + 0.0722 B),
  // Cb = 128 + 224/255 (B - Y')/1.8556, Cr = 128 + 224/255 (R - Y')/1.5748.
  constexpr double ks = 65536.0;
  constexpr double sy = 219.0 / 255.0, sc = 224.0 / 255.0;
  constexpr int yr = static_cast<int>(0.2126 * sy * ks + 0.5), yg = static_cast<int>(0.7152 * sy * ks + 0.5),
                yb = static_cast<int>(0.0722 * sy * ks + 0.5);
  constexpr int ur = -static_cast<int>(0.2126 / 1.8556 * sc * ks + 0.5),
                ug = -static_cast<int>(0.7152 / 1.8556 * sc * ks + 0.5), ub = static_cast<int>(0.5 * sc * ks + 0.5);
  constexpr int vr = static_cast<int>(0.5 * sc * ks + 0.5), vg = -static_cast<int>(0.7152 / 1.5748 * sc * ks + 0.5),
                vb = -static_cast<int>(0.0722 / 1.5748 * sc * ks + 0.5);
  std::uint8_t* Y = out;
  std::uint8_t* U = out + static_cast<size_t>(w) * static_cast<size_t>(h);
  std::uint8_t* V = U + static_cast<size_t>(w / 2) * static_cast<size_t>(h / 2);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* p = rgba + static_cast<size_t>(y) * static_cast<size_t>(w) * 4;
    std::uint8_t* yo = Y + static_cast<size_t>(y) * static_cast<size_t>(w);
    for (int x = 0; x < w; ++x, p += 4)
      yo[x] = static_cast<std::uint8_t>((yr * p[0] + yg * p[1] + yb * p[2] + (16 << 16) + (1 << 15)) >> 16);
  }
  for (int y = 0; y < h / 2; ++y) {
    const std::uint8_t* p0 = rgba + static_cast<size_t>(2 * y) * static_cast<size_t>(w) * 4;
    const std::uint8_t* p1 = p0 + static_cast<size_t>(w) * 4;
    std::uint8_t* uo = U + static_cast<size_t>(y) * static_cast<size_t>(w / 2);
    std::uint8_t* vo = V + static_cast<size_t>(y) * static_cast<size_t>(w / 2);
    for (int x = 0; x < w / 2; ++x, p0 += 8, p1 += 8) {
      const int r = p0[0] + p0[4] + p1[0] + p1[4], g = p0[1] + p0[5] + p1[1] + p1[5],
                b = p0[2] + p0[6] + p1[2] + p1[6];  // 4x the mean
      uo[x] = static_cast<std::uint8_t>((ur * r + ug * g + ub * b + (128 << 18) + (1 << 17)) >> 18);
      vo[x] = static_cast<std::uint8_t>((vr * r + vg * g + vb * b + (128 << 18) + (1 << 17)) >> 18);
    }
  }
}

namespace {

std::vector<std::string> ffmpeg_args(const VideoOptions& o, const std::string& program) {
  const bool yuv = o.pipe == PipeFormat::Yuv420;
  std::vector<std::string> a = {program, "-hide_banner", "-nostats", "-loglevel", "error", "-y",
                                "-f", "rawvideo", "-pix_fmt", yuv ? "yuv420p" : "rgba",
                                "-s", std::to_string(o.width) + "x" + std::to_string(o.height),
                                "-r", std::to_string(o.fps), "-i", "-", "-an"};
  if (!yuv) a.insert(a.end(), {"-vf", "scale=out_color_matrix=bt709:out_range=tv"});
  a.insert(a.end(), {"-c:v", "libx264", "-preset", o.preset, "-crf", std::to_string(o.crf), "-pix_fmt", "yuv420p",
                     "-colorspace", "bt709", "-color_primaries", "bt709", "-color_trc", "bt709",
                     "-color_range", "tv", "-movflags", "+faststart", o.path});
  return a;
}

std::string read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

}  // namespace

std::string ffmpeg_command_line(const VideoOptions& o) {
  std::string out;
  for (const std::string& a : ffmpeg_args(o, o.ffmpeg)) out += (out.empty() ? "" : " ") + a;
  return out;
}

struct FfmpegVideoSink::Impl {
  VideoOptions opt;
  pid_t pid = -1;
  int fd = -1;  // write end of ffmpeg's stdin
  std::string err_path;
  std::thread writer;
  std::mutex mu;
  std::condition_variable cv;
  std::deque<std::vector<std::uint8_t>> queue, free_bufs;
  std::vector<std::uint8_t> yuv;  // the writer thread's converted frame
  bool stop = false;
  bool failed = false;   // the pipe broke (ffmpeg died)
  std::string write_error;
  bool closed = false;

  static constexpr size_t kSlots = 3;

  void run_writer() {
    // Writing to a pipe whose reader is gone raises SIGPIPE: block it in this
    // thread only, so write() returns EPIPE instead of killing the process.
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    for (;;) {
      std::vector<std::uint8_t> buf;
      {
        std::unique_lock<std::mutex> lk(mu);
        cv.wait(lk, [&] { return stop || !queue.empty(); });
        if (queue.empty()) break;  // stop and drained
        buf = std::move(queue.front());
        queue.pop_front();
      }
      bool ok = !failed;
      const std::uint8_t* data = buf.data();
      size_t size = buf.size();
      if (opt.pipe == PipeFormat::Yuv420) {
        rgba_to_yuv420_bt709(buf.data(), opt.width, opt.height, yuv.data());
        data = yuv.data();
        size = yuv.size();
      }
      size_t off = 0;
      while (ok && off < size) {
        const ssize_t n = ::write(fd, data + off, size - off);
        if (n < 0) {
          if (errno == EINTR) continue;
          ok = false;
          std::lock_guard<std::mutex> lk(mu);
          write_error = std::strerror(errno);
          if (errno == EPIPE) {  // consume the pending SIGPIPE of this thread
            struct timespec zero {0, 0};
            sigtimedwait(&set, nullptr, &zero);
          }
        } else {
          off += static_cast<size_t>(n);
        }
      }
      {
        std::lock_guard<std::mutex> lk(mu);
        if (!ok) failed = true;
        free_bufs.push_back(std::move(buf));
      }
      cv.notify_all();
    }
  }

  // Closes the pipe, waits for ffmpeg; "" if it exited 0, else why not.
  std::string finish_process() {
    {
      std::lock_guard<std::mutex> lk(mu);
      stop = true;
    }
    cv.notify_all();
    if (writer.joinable()) writer.join();
    if (fd >= 0) ::close(fd);
    fd = -1;
    if (pid < 0) return "";
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    pid = -1;
    const std::string err = read_all(err_path);
    ::unlink(err_path.c_str());
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !failed) return "";
    std::string why = WIFEXITED(status) ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                        : "was killed by signal " + std::to_string(WTERMSIG(status));
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) why += " (could not run " + opt.ffmpeg + ")";
    return "ffmpeg " + why + " making " + opt.path + (err.empty() ? "" : ": " + err) +
           (write_error.empty() ? "" : " (writing frames: " + write_error + ")");
  }
};

FfmpegVideoSink::FfmpegVideoSink(const VideoOptions& o) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.opt = o;
  if (o.width <= 0 || o.height <= 0 || o.width % 2 || o.height % 2)
    throw RenderError("video " + o.path + ": width and height must be even and positive for H.264 (yuv420p), got " +
                      std::to_string(o.width) + "x" + std::to_string(o.height));
  const std::string program = find_executable(o.ffmpeg);
  if (program.empty()) throw RenderError(missing_ffmpeg_message(o.ffmpeg));

  char tmpl[] = "/tmp/skyherd-ffmpeg-XXXXXX";
  const int err_fd = ::mkstemp(tmpl);
  if (err_fd < 0) throw RenderError(std::string("cannot create a temporary file for ffmpeg: ") + std::strerror(errno));
  ::close(err_fd);
  m.err_path = tmpl;

  int p[2];
  if (::pipe2(p, O_CLOEXEC) != 0) throw RenderError(std::string("pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, p[0], 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, m.err_path.c_str(), O_WRONLY | O_TRUNC, 0);
  const std::vector<std::string> args = ffmpeg_args(o, program);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int rc = ::posix_spawn(&m.pid, program.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(p[0]);
  if (rc != 0) {
    ::close(p[1]);
    ::unlink(m.err_path.c_str());
    m.pid = -1;
    throw RenderError("cannot run " + program + ": " + std::strerror(rc));
  }
  m.fd = p[1];
  // A larger pipe (up to the system's pipe-max-size, 1 MiB by default) means
  // fewer hand-overs per frame between the writer thread and ffmpeg.
  ::fcntl(m.fd, F_SETPIPE_SZ, 1 << 20);
  const size_t bytes = static_cast<size_t>(o.width) * static_cast<size_t>(o.height) * 4;
  for (size_t k = 0; k < Impl::kSlots; ++k) m.free_bufs.emplace_back(bytes);
  if (o.pipe == PipeFormat::Yuv420) m.yuv.resize(bytes / 4 * 3 / 2);
  m.writer = std::thread([&m] { m.run_writer(); });
}

FfmpegVideoSink::~FfmpegVideoSink() {
  Impl& m = *impl_;
  if (m.closed) return;
  // Abandoned: stop ffmpeg and remove the partial video.
  if (m.pid > 0) ::kill(m.pid, SIGTERM);
  m.finish_process();
  ::unlink(m.opt.path.c_str());
}

void FfmpegVideoSink::write(const ImageView& frame) {
  Impl& m = *impl_;
  if (m.closed) throw RenderError("video " + m.opt.path + ": write after close");
  if (frame.width != m.opt.width || frame.height != m.opt.height)
    throw RenderError("video " + m.opt.path + ": frame is " + std::to_string(frame.width) + "x" +
                      std::to_string(frame.height) + ", expected " + std::to_string(m.opt.width) + "x" +
                      std::to_string(m.opt.height));
  std::vector<std::uint8_t> buf;
  {
    std::unique_lock<std::mutex> lk(m.mu);
    m.cv.wait(lk, [&] { return m.failed || !m.free_bufs.empty(); });
    if (m.failed) {
      lk.unlock();
      m.closed = true;
      const std::string why = m.finish_process();
      ::unlink(m.opt.path.c_str());
      throw RenderError(why.empty() ? "ffmpeg stopped reading frames for " + m.opt.path : why);
    }
    buf = std::move(m.free_bufs.front());
    m.free_bufs.pop_front();
  }
  std::memcpy(buf.data(), frame.rgba, frame.bytes());
  {
    std::lock_guard<std::mutex> lk(m.mu);
    m.queue.push_back(std::move(buf));
  }
  m.cv.notify_all();
  ++count_;
}

void FfmpegVideoSink::close() {
  Impl& m = *impl_;
  if (m.closed) return;
  m.closed = true;
  const std::string why = m.finish_process();
  if (!why.empty()) {
    ::unlink(m.opt.path.c_str());
    throw RenderError(why);
  }
}

}  // namespace skyherd
