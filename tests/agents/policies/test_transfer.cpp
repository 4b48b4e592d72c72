// Transfer of a conv policy to another corridor: the target's means are the source encoder's
// features of the target observation (normalised with the target's statistics) read at the
// target's controlled cells through the shared head, or through MWR's reference head W_0,
// computed here by hand from the source's weights; the same layout with the source's own
// statistics reproduces the source exactly; what cannot transfer is refused.
#include <gtest/gtest.h>

#include "agents/policies/transfer.hpp"
#include "core/error.hpp"
#include "policy_specs.hpp"

using namespace lwrl;

namespace {
// A corridor of 31 cells with 3 ramps at other places and other rate bounds.
EnvSpec other_corridor() {
  EnvSpec s;
  s.name = "other";
  s.observation = Box::unbounded({31, 3});
  s.action = Box::uniform({3}, 200.f, 1500.f);
  s.controlled_cells = {4, 19, 30};
  return s;
}

PolicyConfig conv_config(const std::string& heads) {
  PolicyConfig c;
  c.network = "conv";
  c.heads = heads;
  c.last_layer_scale = 1.0;  // heads large enough that W_j and W_0 give different means
  return c;
}

// Statistics with a known mean and variance per element: obs of a few random rows.
RunningMeanStd stats_of(const torch::Tensor& rows) {
  RunningMeanStd s(static_cast<std::size_t>(rows.size(1)));
  const torch::Tensor c = rows.contiguous();
  s.update(span<const float>(c.data_ptr<float>(), static_cast<std::size_t>(c.numel())),
           static_cast<std::size_t>(c.size(0)));
  return s;
}

// mean_j = <w, enc(xn)[:, cell_j]> + b, xn = clamp((x - m) / sqrt(v + eps), +-10), by hand.
torch::Tensor means_by_hand(GaussianPolicy& src, const torch::Tensor& obs,
                            const RunningMeanStd& stats, const std::vector<int>& cells,
                            const torch::Tensor& w, const torch::Tensor& b) {
  const int64_t B = obs.size(0), N = obs.size(1), F = obs.size(2);
  const auto& m = stats.mean();
  const auto v = stats.var();
  torch::Tensor mean = torch::tensor(m, torch::kFloat64).to(torch::kFloat32);
  torch::Tensor sd = torch::sqrt(torch::tensor(v, torch::kFloat64) + 1e-8).to(torch::kFloat32);
  const torch::Tensor xn =
      torch::clamp((obs.reshape({B, N * F}) - mean) / sd, -10, 10).reshape({B, N, F});
  const torch::Tensor feat = src->encoder->forward(xn.transpose(1, 2));  // [B, m, N]
  std::vector<torch::Tensor> cols;
  for (int c : cells) cols.push_back((feat.select(2, c) * w.reshape({1, -1})).sum(1) + b.item<float>());
  return torch::stack(cols, 1);
}
}  // namespace

TEST(Transfer, SharedHeadRunsTheSourceWeightsAtTheTargetRamps) {
  torch::manual_seed(3);
  GaussianPolicy src(conv_config("shared"), lwrl::testing::corridor_spec());
  const EnvSpec dst = other_corridor();
  const torch::Tensor obs = torch::rand({5, 31, 3});
  const RunningMeanStd stats = stats_of(torch::rand({7, 93}) * 2 + 0.5);
  GaussianPolicy t = transfer_policy(src, dst, stats);
  torch::NoGradGuard g;
  const torch::Tensor expect = means_by_hand(src, obs, stats, dst.controlled_cells,
                                             src->heads->mean_weight, src->heads->mean_bias);
  EXPECT_TRUE(torch::allclose(t->dist(obs).mean, expect, 1e-5, 1e-6));
  // The target's own action box: policy space [-1, 1] maps onto [200, 1500] veh/h.
  EXPECT_FLOAT_EQ(t->to_env_action(torch::ones({1, 3}))[0][1].item<float>(), 1500.f);
  EXPECT_FLOAT_EQ(t->to_env_action(-torch::ones({1, 3}))[0][2].item<float>(), 200.f);
}

TEST(Transfer, MwrUsesTheReferenceHeadForEveryTargetRamp) {
  torch::manual_seed(4);
  GaussianPolicy src(conv_config("mwr"), lwrl::testing::corridor_spec());
  {
    torch::NoGradGuard g;  // trained-looking heads: every W_j away from W_0
    src->heads->mean_weight.add_(torch::randn_like(src->heads->mean_weight));
    src->heads->mean_bias.add_(torch::randn_like(src->heads->mean_bias));
    src->log_std.copy_(torch::tensor({-1.0f, -0.5f, -1.5f, -1.0f}));
  }
  const EnvSpec dst = other_corridor();
  const torch::Tensor obs = torch::rand({4, 31, 3});
  const RunningMeanStd stats = stats_of(torch::rand({6, 93}));
  GaussianPolicy t = transfer_policy(src, dst, stats);
  torch::NoGradGuard g;
  const torch::Tensor mu = t->dist(obs).mean;
  const torch::Tensor by_w0 = means_by_hand(src, obs, stats, dst.controlled_cells,
                                            src->heads->ref_mean_weight, src->heads->ref_mean_bias);
  EXPECT_TRUE(torch::allclose(mu, by_w0, 1e-5, 1e-6));
  const torch::Tensor by_w1 = means_by_hand(src, obs, stats, dst.controlled_cells,
                                            src->heads->mean_weight[1], src->heads->mean_bias[1]);
  EXPECT_FALSE(torch::allclose(mu, by_w1, 1e-3, 1e-3));  // not some trained ramp's head
  EXPECT_NEAR(t->log_std.mean().item<double>(), -1.0, 1e-6);
  EXPECT_NEAR((t->log_std.max() - t->log_std.min()).item<double>(), 0.0, 1e-7);
  EXPECT_NEAR(t->regularizer().item<double>(), 0.0, 1e-10);  // every W_j = W_0
}

TEST(Transfer, TheSameLayoutWithTheSourceStatisticsReproducesTheSource) {
  torch::manual_seed(5);
  GaussianPolicy src(conv_config("shared"), lwrl::testing::corridor_spec());
  src->update_normalizer(torch::rand({9, 20, 3}) * 3);
  EXPECT_TRUE(same_layout(src->spec(), lwrl::testing::corridor_spec()));
  EXPECT_FALSE(same_layout(src->spec(), other_corridor()));
  GaussianPolicy t = transfer_policy(src, lwrl::testing::corridor_spec(), src->obs_stats());
  torch::NoGradGuard g;
  const torch::Tensor obs = torch::rand({3, 20, 3}) * 3;
  EXPECT_TRUE(torch::equal(t->dist(obs).mean, src->dist(obs).mean));
}

TEST(Transfer, RefusesWhatCannotTransfer) {
  const EnvSpec dst = other_corridor();
  const RunningMeanStd stats(93);
  GaussianPolicy indep(conv_config("independent"), lwrl::testing::corridor_spec());
  EXPECT_THROW(transfer_policy(indep, dst, stats), InputError);
  PolicyConfig mlp;
  GaussianPolicy m(mlp, lwrl::testing::corridor_spec());
  EXPECT_THROW(transfer_policy(m, dst, stats), InputError);
  GaussianPolicy ok(conv_config("shared"), lwrl::testing::corridor_spec());
  EnvSpec two = dst;
  two.observation = Box::unbounded({31, 2});
  EXPECT_THROW(transfer_policy(ok, two, RunningMeanStd(62)), InputError);
  EXPECT_THROW(transfer_policy(ok, dst, RunningMeanStd(60)), InputError);
}
