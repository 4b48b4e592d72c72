// Timing of the I-210 conv policy (3 Conv1D layers 16-16-8, kernel 5, MWR heads over 29 ramp
// cells of 167): mean forward, forward + log-prob backward, and the exported TorchScript forward.
#include <benchmark/benchmark.h>

#include "agents/policies/export.hpp"

using namespace lwrl;

namespace {
EnvSpec i210_like_spec() {
  EnvSpec s;
  s.name = "i210e-shape";
  s.observation = Box::unbounded({167, 3});
  s.action = Box::uniform({29}, 0.f, 1.f);
  for (int j = 0; j < 29; ++j) s.controlled_cells.push_back(3 + j * 5 + (j % 3));
  return s;
}
GaussianPolicy conv_policy() {
  torch::set_num_threads(1);
  PolicyConfig c;
  c.network = "conv";
  c.heads = "mwr";
  return GaussianPolicy(c, i210_like_spec());
}
}  // namespace

// Multiply-adds x 2 per sample of the three convolutions (167 cells; 3->16->16->8, kernel 5):
// forward, and backward (weight gradients of every layer, input gradients of layers 2 and 3;
// the observation needs none). The heads and activations are a few percent more.
constexpr double kCells = 167, kMacs1 = 3 * 16 * 5, kMacs23 = 16 * 16 * 5 + 16 * 8 * 5;
constexpr double kForwardFlops = 2 * kCells * (kMacs1 + kMacs23);
constexpr double kBackwardFlops = kForwardFlops + 2 * kCells * kMacs23;
void report_flops(benchmark::State& st, double flops_per_sample) {
  st.counters["GFLOPs"] = benchmark::Counter(flops_per_sample * 1e-9 * st.iterations() *
                                                 st.range(0), benchmark::Counter::kIsRate);
}

// range(1) = 0 runs the convolutions without oneDNN (im2col + BLAS).
void select_backend(const benchmark::State& st) {
  at::globalContext().setUserEnabledMkldnn(st.range(1) != 0);
}

static void BM_ConvPolicyForward(benchmark::State& st) {
  select_backend(st);
  auto p = conv_policy();
  const auto obs = torch::rand({st.range(0), 167, 3});
  torch::NoGradGuard ng;
  for (auto _ : st) benchmark::DoNotOptimize(p->dist(obs).mean.data_ptr<float>());
  st.SetItemsProcessed(st.iterations() * st.range(0));
  report_flops(st, kForwardFlops);
}
BENCHMARK(BM_ConvPolicyForward)->ArgsProduct({{1, 64, 1024, 3600}, {0, 1}})->Unit(benchmark::kMillisecond);

static void BM_ConvPolicyForwardBackward(benchmark::State& st) {
  select_backend(st);
  auto p = conv_policy();
  const auto obs = torch::rand({st.range(0), 167, 3});
  const auto act = torch::randn({st.range(0), 29});
  for (auto _ : st) {
    p->zero_grad();
    auto loss = -GaussianPolicyImpl::log_prob(p->dist(obs), act).mean() + p->regularizer();
    loss.backward();
  }
  st.SetItemsProcessed(st.iterations() * st.range(0));
  report_flops(st, kForwardFlops + kBackwardFlops);
}
BENCHMARK(BM_ConvPolicyForwardBackward)->ArgsProduct({{64, 1024, 3600}, {0, 1}})->Unit(benchmark::kMillisecond);

static void BM_ExportedForward(benchmark::State& st) {
  auto p = conv_policy();
  auto m = export_module(p);
  const auto obs = torch::rand({st.range(0), 167, 3});
  torch::NoGradGuard ng;
  for (auto _ : st) benchmark::DoNotOptimize(m.forward({obs}).toTensor().data_ptr<float>());
  st.SetItemsProcessed(st.iterations() * st.range(0));
}
BENCHMARK(BM_ExportedForward)->Arg(1)->Arg(64)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
