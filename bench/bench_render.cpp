// Rendering speed: the whole path of a video frame (records -> FrameData ->
// scene -> OSMesa/llvmpipe -> ffmpeg/x264 veryfast) at 1280x720, with 15 and
// 1,000 agents, and the paper scenario's full 200 s video rendered from its
// run directory. Frames per second are the `frames/s` counters (medians over
// the repetitions). Needs ffmpeg on PATH; the *_RenderOnly rows do not.
//
//   build/bench/skyherd_bench --benchmark_filter=Render
//
// Synthetic flock: N sheep on a lattice at 3 m spacing, swaying, in four
// clusters (four colours), with 4 s trails; the navigator circles them and
// has a 34-point predicted path; one contact every 10 s.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "apps/render_command.hpp"
#include "apps/runner.hpp"
#include "render/frame_sink.hpp"
#include "render/run_renderer.hpp"
#include "scenarios/scenario_io.hpp"

namespace skyherd {
namespace {

constexpr int kFrames = 240;  // per iteration: 8 s of video

// CPU seconds used so far by this process (all threads, llvmpipe's included)
// and by its finished children (ffmpeg): the work, whatever else the machine
// is running.
double cpu_seconds() {
  double t = 0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    getrusage(who, &u);
    t += static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }
  return t;
}

SceneInfo flock_info(int n_sheep) {
  SceneInfo i;
  i.n_sheep = n_sheep;
  i.goal_m = Vec3(0, -60, 30);
  i.goal_radius_m = 5;
  i.r_indiv_m = 0.25;
  i.r_safe_m = 0.75;
  i.navigator_sensing_radius_m = 60;
  i.navigator_type = "dwa";
  return i;
}

// Feeds b the records of a synthetic run until it has emitted `frames` frames.
void feed_flock(const SceneInfo& info, const RenderSettings& rs, int frames, FrameDataBuilder* b) {
  const int n = info.n_sheep;
  const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n))));
  const double dt = 0.06;
  std::vector<int> ids(static_cast<size_t>(n)), labels(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    ids[static_cast<size_t>(i)] = i;
    labels[static_cast<size_t>(i)] = (i * 4) / n;
  }
  const double t_end = frames * rs.playback / rs.fps;
  Sample s;
  for (std::int64_t step = 0;; ++step) {
    const double t = static_cast<double>(step) * dt;
    if (step % 5 == 0) {  // a replan every 0.3 s
      b->add_clusters(step, t, ids, labels);
      std::vector<Vec3> path;
      for (int k = 0; k <= 33; ++k) path.emplace_back(30 * std::cos(0.1 * (t + 0.06 * k)), 30 * std::sin(0.1 * (t + 0.06 * k)), 35);
      b->add_predicted_path(step, t, path);
    }
    if (step == 0) b->add_mode(step, t, "collection");
    if (step % 167 == 0) b->add_contact_begin(step, t);
    s.step = step;
    s.t_s = t;
    s.p_m.resize(static_cast<size_t>(n) + 1);
    for (int i = 0; i < n; ++i) {
      const int x = i % side, y = (i / side) % side, z = i / (side * side);
      s.p_m[static_cast<size_t>(i)] =
          Vec3(3.0 * x + std::sin(0.5 * t + 0.1 * i), 3.0 * y - 0.5 * t, 20 + 3.0 * z + 0.5 * std::cos(0.3 * t + i));
    }
    s.p_m[static_cast<size_t>(n)] = Vec3(30 * std::cos(0.1 * t), 30 * std::sin(0.1 * t), 35);
    b->add_sample(s);
    if (t >= t_end) break;
  }
  b->finish();
}

void render_flock(benchmark::State& bs, bool encode, bool rgba_pipe = false) {
  const int agents = static_cast<int>(bs.range(0));
  if (encode && find_executable("ffmpeg").empty()) {
    bs.SkipWithError("ffmpeg not found on PATH");
    return;
  }
  const SceneInfo info = flock_info(agents - 1);
  RenderSettings rs;  // defaults: 1280x720, 30 fps, follow camera, 4 s trails
  const std::string video = (std::filesystem::temp_directory_path() / "skyherd_bench_render.mp4").string();
  std::int64_t frames = 0;
  const double cpu0 = cpu_seconds();
  for (auto _ : bs) {
    RenderOutputs out;
    if (encode) out.video_path = video;
    out.rgba_pipe = rgba_pipe;
    out.on_frame = [](const FrameData&, const ImageView&) {};  // draw every frame, also without a video
    RunRenderer r(info, rs, out);
    feed_flock(info, rs, kFrames, &r.builder());
    frames += r.finish().frames;
  }
  const double cpu = cpu_seconds() - cpu0;
  std::filesystem::remove(video);
  bs.counters["frames/s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  bs.counters["cpu_ms/frame"] = 1e3 * cpu / static_cast<double>(frames);  // render + conversion + ffmpeg
}

void BM_RenderEncode720p(benchmark::State& bs) { render_flock(bs, true); }
void BM_RenderOnly720p(benchmark::State& bs) { render_flock(bs, false); }
// The same with RGBA frames on ffmpeg's stdin, converted by ffmpeg (for comparison).
void BM_RenderEncodeRgbaPipe720p(benchmark::State& bs) { render_flock(bs, true, true); }
BENCHMARK(BM_RenderEncodeRgbaPipe720p)->Arg(15)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_RenderEncode720p)->Arg(15)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_RenderOnly720p)->Arg(15)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->Repetitions(3)->ReportAggregatesOnly(true);

// The paper scenario run to its full 200 s (not stopping when all are in the
// goal), then its video rendered from the run directory as `skyherd render`
// does (default settings: 1500 frames). Time per iteration = the whole video.
void BM_RenderPaperFullVideo(benchmark::State& bs) {
  if (find_executable("ffmpeg").empty()) {
    bs.SkipWithError("ffmpeg not found on PATH");
    return;
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "skyherd_bench_paper_run";
  const Scenario s = load_scenario(std::string(SKYHERD_SOURCE_DIR) + "/scenarios/paper_dispersed.yaml",
                                   {"goal.stop_when_all_in=false"});
  RunOptions ro;
  ro.out_dir = dir.string();
  run_scenario(s, ro);
  const SceneInfo info = scene_info_of(s);
  const RenderSettings rs;
  std::int64_t frames = 0;
  const double cpu0 = cpu_seconds();
  for (auto _ : bs) {
    RenderOutputs out;
    out.video_path = (dir / "video.mp4").string();
    frames += render_recorded_run(dir.string(), info, rs, out).frames;
  }
  bs.counters["cpu_s"] = (cpu_seconds() - cpu0) / static_cast<double>(bs.iterations());
  std::filesystem::remove_all(dir);
  bs.counters["frames/s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  bs.counters["frames"] = static_cast<double>(frames) / static_cast<double>(bs.iterations());
}
BENCHMARK(BM_RenderPaperFullVideo)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1)->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace skyherd
