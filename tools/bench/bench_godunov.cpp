// Godunov cell updates per second on one core (target >= 1e8): items_per_second below.
#include <benchmark/benchmark.h>

#include "envs/lwr/godunov.hpp"

using namespace lwrl::lwr;

namespace {
FundamentalDiagram diagram(int shape) {
  switch (shape) {
    case 0: return FundamentalDiagram::greenshields(60, 1000);
    case 1: return FundamentalDiagram::triangular(60, 20, 1000).with_capacity(10000);
    default: return FundamentalDiagram::smooth(60, 1000, 2);
  }
}

void BM_godunov(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0));
  const bool ramps = state.range(2) != 0;
  const FundamentalDiagram fd = diagram(static_cast<int>(state.range(1)));
  const double dx = 0.25, dt = 0.9 * dx / fd.max_wave_speed();
  Godunov g(fd.shape(), cells, dx, dt, fd.exponent());
  g.set_uniform(fd);
  for (int i = 0; i < cells; ++i) g.density()[i] = (i % 7) * 0.1 * fd.rho_jam();
  if (ramps)
    for (int i = 1; i < cells; i += 3) {
      g.set_ramp_demand(i, 500);
      if (i + 1 < cells) g.set_split_ratio(i + 1, 0.1);
    }
  for (auto _ : state) {
    benchmark::DoNotOptimize(g.step(0.5 * fd.capacity()));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * cells);
  state.SetLabel(fd_shape_name(fd.shape()) + (ramps ? "+ramps" : ""));
}
}  // namespace

BENCHMARK(BM_godunov)
    ->ArgNames({"cells", "shape", "ramps"})
    ->Args({20, 1, 0})
    ->Args({1000, 0, 0})
    ->Args({1000, 1, 0})
    ->Args({1000, 2, 0})
    ->Args({1000, 1, 1})
    ->Args({30, 0, 1});


// One default Bay Bridge episode (240 decisions x 2 substeps x 20 cells); target < 1 ms.
#include "envs/bay_bridge/bay_bridge.hpp"
namespace {
void BM_bay_bridge_episode(benchmark::State& state) {
  lwrl::BayBridge env{lwrl::BayBridgeConfig{}};
  std::vector<float> obs(env.spec().obs_size()), act(1, 6000.0f);
  uint64_t seed = 0;
  for (auto _ : state) {
    env.reset(seed++, obs);
    while (!env.step(act, obs).done()) {}
    benchmark::DoNotOptimize(obs.data());
  }
}
}  // namespace
BENCHMARK(BM_bay_bridge_episode)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
