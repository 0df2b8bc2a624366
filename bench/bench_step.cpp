// One full simulation step (observation, sheep model, caps, navigator, engine
// step with contact detection) at N = 14, 100, 1,000 and 10,000 sheep.
// Layout: the paper scenario's parameters with the sheep on a cubic lattice at
// 3 m spacing (about the model's equilibrium spacing), the navigator pushing
// from one side, so the neighbour counts are those of a real flock.
#include <benchmark/benchmark.h>

#include <cmath>

#include "sim/simulation.hpp"
#include "scenarios/scenario_io.hpp"

namespace skyherd {
namespace {

Scenario lattice_scenario(int n) {
  // Loaded as shipped, then given N sheep on the lattice (plain data): the
  // shipped cluster placement cannot hold thousands of sheep.
  Scenario s = load_scenario(std::string(SKYHERD_SOURCE_DIR) + "/scenarios/paper_dispersed.yaml",
                             {"navigator.type=strombom"});
  s.sheep.count = n;
  const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n))));
  const double spacing_m = 3.0;
  s.sheep.placement.type = PlacementType::Explicit;
  s.sheep.placement.positions_m.clear();
  for (int i = 0; i < n; ++i) {
    const int x = i % side, y = (i / side) % side, z = i / (side * side);
    s.sheep.placement.positions_m.emplace_back(x * spacing_m, y * spacing_m, 10 + z * spacing_m);
  }
  const double mid = 0.5 * (side - 1) * spacing_m;
  s.navigator.start_m = Vec3(mid, -8.0, 10 + mid);
  return s;
}

void BM_FullStep(benchmark::State& bs) {
  const Scenario s = lattice_scenario(static_cast<int>(bs.range(0)));
  Simulation sim(s);
  for (auto _ : bs) {
    sim.step();
  }
  bs.SetItemsProcessed(bs.iterations());  // items/s = steps/s
}
BENCHMARK(BM_FullStep)->Arg(14)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace skyherd
