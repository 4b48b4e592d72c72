// Baseline fits on a rank's share of the batch against the fit of one process on all rows,
// on one process, on 2 and 3 rank threads and, under mpiexec, on the MPI world: the linear
// feature baseline (summed normal equations) and the value network (minibatches of the global
// rows, gradients summed over the ranks) predict the same values.
#include <gtest/gtest.h>

#include "agents/policies/baseline.hpp"
#include "core/torch/shard.hpp"
#include "tests/dist/ranks.hpp"

using namespace lwrl;

namespace {
constexpr int64_t kHorizon = 40, kSlots = 2, kObs = 3;

EnvSpec spec() {
  EnvSpec s;
  s.name = "fit";
  s.observation = Box::unbounded({kObs});
  s.action = Box::uniform({1}, -1.f, 1.f);
  s.horizon = static_cast<int>(kHorizon);
  return s;
}

void expect_same_fit(dist::Communicator& w, const BaselineConfig& cfg, double tolerance) {
  const int64_t n_total = kSlots * w.size();
  const Shard shard = Shard::of_batch(w, kHorizon, kSlots, n_total, kSlots * w.rank());
  // A known target: returns are a smooth function of observation and time plus noise.
  torch::manual_seed(3);
  const torch::Tensor obs = torch::randn({shard.global_rows, kObs});
  const torch::Tensor t = (torch::arange(shard.global_rows) / n_total).floor().to(torch::kFloat32);
  const torch::Tensor ret = obs.select(1, 0) * 2 - obs.select(1, 2).pow(2) + 0.05 * t +
                            0.1 * torch::randn({shard.global_rows});
  const auto rows = [&](const torch::Tensor& x) {
    return shard.distributed() ? x.index_select(0, shard.global_index) : x;
  };
  torch::manual_seed(5);
  auto whole = make_baseline(cfg, spec());
  torch::manual_seed(5);
  auto shared = make_baseline(cfg, spec());
  whole->fit(obs, t, ret);
  shared->fit(rows(obs), rows(t), rows(ret), shard);
  const torch::Tensor a = whole->predict(obs, t), b = shared->predict(obs, t);
  const double scale = a.abs().max().item<double>();
  EXPECT_GT(scale, 0.1);
  EXPECT_LT((a - b).abs().max().item<double>(), tolerance * scale);
}
}  // namespace

TEST(DistributedBaselineFit, LinearFeatureBaselineEqualsTheWholeBatchFit) {
  BaselineConfig cfg;
  cfg.type = "linear";
  lwrl::testing::on_every_world([&](dist::Communicator& w) { expect_same_fit(w, cfg, 1e-6); });
}

TEST(DistributedBaselineFit, ValueNetworkEqualsTheWholeBatchFit) {
  BaselineConfig cfg;
  cfg.type = "value_net";
  cfg.hidden = {16};
  cfg.epochs = 3;
  cfg.minibatch_size = 24;  // minibatches straddle the ranks' rows unevenly
  lwrl::testing::on_every_world([&](dist::Communicator& w) { expect_same_fit(w, cfg, 1e-4); });
}
