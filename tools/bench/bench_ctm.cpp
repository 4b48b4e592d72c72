// CTM speed on the built-in i210e (brief targets: >= 1e8 cell updates/s on one core; a 4.5 h
// episode under NoRM, warm-up included, in < 10 ms).
#include <benchmark/benchmark.h>

#include <limits>
#include <vector>

#include "agents/controllers/controllers.hpp"
#include "core/episode.hpp"
#include "envs/ctm/ctm.hpp"
#include "envs/freeway/freeway.hpp"
#include "envs/scenario/builtin.hpp"

using namespace lwrl;

// Ctm::step at the 15:00 peak (congested state after a warm-up), metered at 600 veh/h.
static void BM_CtmCellUpdates(benchmark::State& state) {
  Ctm ctm(builtin_i210e());
  std::vector<double> rate(ctm.num_on_ramps(), 600.0);
  double t = 13 * 3600;
  for (; t < 15 * 3600; t += ctm.dt()) ctm.step(t, {});
  for (auto _ : state) {
    ctm.step(t, rate);
    benchmark::DoNotOptimize(ctm.vehicles().data());
  }
  state.counters["cell_updates_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * ctm.num_cells()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CtmCellUpdates);

// One Freeway episode: 30 min warm-up + 4 h under NoRM (4050 CTM steps).
static void BM_I210eEpisodeNoRM(benchmark::State& state) {
  Freeway env(FreewayConfig{}, builtin_i210e());
  NoRM norm;
  uint64_t seed = 0;
  for (auto _ : state) {
    const EpisodeResult r = run_episode(env, norm, seed++);
    benchmark::DoNotOptimize(r.metrics.vht_mainline);
  }
  state.SetLabel("4.5 h simulated");
}
BENCHMARK(BM_I210eEpisodeNoRM)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
