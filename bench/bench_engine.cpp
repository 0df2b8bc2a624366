// One engine step (integration + Bullet contact detection, or Bullet's
// dynamics in bounce mode) in a scenario-like layout. items_per_second is
// steps/s. Run e.g.
//   skyherd_bench --benchmark_filter=EngineStep --benchmark_repetitions=5
//                 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "engine/physics_world.hpp"

namespace skyherd {
namespace {

constexpr double kBenchDt_s = 0.06;
constexpr double kBenchRIndiv_m = 0.5;
constexpr double kSpacing_m = 3.0;
constexpr double kSpeed_mps = 0.3;
constexpr int kFlipEvery = 100;  // steps; keeps the layout in place over long runs

// N sheep in three clusters 100 m apart at 30-40 m altitude, each a jittered
// cubic lattice 3 m apart, plus the navigator beside them. Velocities are
// random and slow (0.3 m/s).
WorldState bench_layout(int n_sheep, std::uint64_t seed) {
  Rng rng(seed);
  WorldState s;
  s.n_sheep = n_sheep;
  const int n_clusters = 3;
  for (int c = 0; c < n_clusters; ++c) {
    const int count = n_sheep / n_clusters + (c < n_sheep % n_clusters ? 1 : 0);
    const int side = std::max(1, static_cast<int>(std::ceil(std::cbrt(static_cast<double>(count)))));
    const Vec3 centre(100.0 * c, 0, 35);
    for (int k = 0; k < count; ++k) {
      const Vec3 cell(k % side, (k / side) % side, k / (side * side));
      const Vec3 jitter(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
      s.p_m.push_back(centre + kSpacing_m * (cell - Vec3::Constant((side - 1) / 2.0)) + jitter);
    }
  }
  s.p_m.push_back(Vec3(-60, 0, 35));  // navigator
  for (std::size_t i = 0; i < s.p_m.size(); ++i) {
    const Vec3 dir(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.3, 0.3));
    s.v_mps.push_back(kSpeed_mps * dir.normalized());
  }
  return s;
}

void BM_EngineStep(benchmark::State& state) {
  const int n_sheep = static_cast<int>(state.range(0));
  const ContactResponse resp = state.range(1) ? ContactResponse::Bounce : ContactResponse::None;
  WorldState s = bench_layout(n_sheep, 42);
  EngineConfig cfg;
  cfg.dt_s = kBenchDt_s;
  cfg.r_indiv_m = kBenchRIndiv_m;
  cfg.n_sheep = n_sheep;
  cfg.response = resp;
  PhysicsWorld world(cfg, s);
  const std::vector<Vec3> a(s.p_m.size(), Vec3::Zero());
  std::int64_t contacts = 0;
  for (auto _ : state) {
    world.step(a, &s);
    contacts += static_cast<std::int64_t>(world.contacts().size());
    if (s.step % kFlipEvery == 0)
      for (Vec3& v : s.v_mps) v = -v;
    benchmark::DoNotOptimize(s.p_m.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["contacts_per_step"] =
      benchmark::Counter(static_cast<double>(contacts) / static_cast<double>(state.iterations()));
}

BENCHMARK(BM_EngineStep)
    ->ArgNames({"n", "bounce"})
    ->ArgsProduct({{14, 100, 1000, 10000}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace skyherd
