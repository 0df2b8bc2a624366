// libFuzzer target: the scenario loader (parse_scenario) on the input as a
// file and as a --set override over a small scenario. A scenario that loads
// must write (to_yaml) a file that loads back to the same text.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz/fuzz_support.hpp"
#include "scenarios/scenario_io.hpp"

namespace {

// A small base for the overrides (yaml-cpp takes milliseconds for the paper
// file; a small base keeps the fuzzer fast). The dwa navigator, so that the
// relations and sizes of its keys are checked.
const char* const kBase =
    "seed: 7\n"
    "dt: 0.06\n"
    "duration: 2\n"
    "goal: {position: [0, -100, 40], radius: 5}\n"
    "sheep:\n"
    "  count: 2\n"
    "  placement: {type: explicit, positions: [[0, 0, 10], [5, 0, 10]]}\n"
    "navigator: {type: dwa, start: [0, 50, 10]}\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace skyherd;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_only_input_errors("scenario file", [&] {
    const Scenario s = parse_scenario(text, "fuzz.yaml");
    const std::string written = to_yaml(s);
    const std::string again = to_yaml(parse_scenario(written, "written.yaml"));
    if (again != written) {
      std::fprintf(stderr, "to_yaml does not read back:\n%s\n---\n%s\n", written.c_str(), again.c_str());
      std::abort();
    }
  });
  fuzz::expect_only_input_errors("override", [&] { parse_scenario(kBase, "base.yaml", {text}); });
  return 0;
}
