// libFuzzer target: the CSV readers. The first byte picks the reader, the
// rest is the file: 0 the audit's TrajectoryReader (audit/trajectory_reader),
// 1 the renderer's read_trajectory, 2-4 a run directory's events.csv,
// clusters.csv and predicted_paths.csv (render/run_reader).
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "audit/trajectory_reader.hpp"
#include "fuzz/fuzz_support.hpp"
#include "render/run_reader.hpp"

namespace fs = std::filesystem;

namespace {

// A directory of this process for the files the readers open.
const fs::path& work_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("skyherd_fuzz_csv_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

const char* const kEventsHeader = "step,t,kind,agent_a,agent_b,end_step,end_t,value,detail\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace skyherd;
  if (size == 0) return 0;
  const int which = data[0] % 5;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  const fs::path dir = work_dir();
  for (const char* f : {"events.csv", "clusters.csv", "predicted_paths.csv"}) fs::remove(dir / f);
  switch (which) {
    case 0:
      write_file(dir / "trajectory.csv", text);
      fuzz::expect_only_input_errors("audit trajectory", [&] {
        TrajectoryReadOptions opt;
        opt.navigator_id = 2;
        TrajectoryReader r((dir / "trajectory.csv").string(), opt);
        double t = 0;
        std::vector<AgentSample> agents;
        while (r.next(&t, &agents)) {
        }
      });
      break;
    case 1:
      write_file(dir / "trajectory.csv", text);
      fuzz::expect_only_input_errors("render trajectory", [&] {
        read_trajectory((dir / "trajectory.csv").string(), 3, [](const Sample&) {});
      });
      break;
    default: {
      const char* name = which == 2 ? "events.csv" : which == 3 ? "clusters.csv" : "predicted_paths.csv";
      if (which != 2) write_file(dir / "events.csv", kEventsHeader);
      write_file(dir / name, text);
      fuzz::expect_only_input_errors(name, [&] { read_run_records(dir.string()); });
      break;
    }
  }
  return 0;
}
