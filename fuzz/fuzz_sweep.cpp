// libFuzzer target: the sweep loader (parse_sweep) on the input as a sweep
// file in sweeps/ (so `base: ../scenarios/...` finds the shipped scenarios),
// and the expansion of a small sweep that loads.
#include <cstdint>
#include <string>

#include "fuzz/fuzz_support.hpp"
#include "scenarios/sweep_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace skyherd;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_only_input_errors("sweep", [&] {
    const Sweep sw = parse_sweep(text, std::string(SKYHERD_SOURCE_DIR) + "/sweeps/fuzz_input.yaml");
    double runs = sw.reps();
    for (const SweepAxis& a : sw.axes) runs *= static_cast<double>(a.values.size());
    if (runs <= 1000) expand_sweep(sw);
  });
  return 0;
}
