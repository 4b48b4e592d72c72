// The mean-bound penalty c_B mean_rows mean_j max(0, |mu_j| - b)^2: its value and gradient by
// hand, and what it does in an update whose advantages carry no signal (all zero): a mean
// beyond the bound moves back towards it, a mean inside the box does not move, and without the
// penalty nothing moves.
#include <gtest/gtest.h>

#include "algos/ppo_clip.hpp"
#include "algos/vpg.hpp"
#include "algo_fixtures.hpp"

using namespace lwrl;
using namespace lwrl::testing;

TEST(MeanBoundPenalty, ValueAndGradientByHand) {
  torch::Tensor mu = torch::tensor({{1.5, -0.2}, {-1.3, 0.9}}, torch::requires_grad());
  const torch::Tensor p = mean_bound_penalty(mu, 1.0);
  ASSERT_EQ(p.sizes(), (std::vector<int64_t>{2}));
  EXPECT_NEAR(p[0].item<double>(), 0.5 * 0.5 * 0.5, 1e-6);   // (0.5^2 + 0) / 2
  EXPECT_NEAR(p[1].item<double>(), 0.3 * 0.3 * 0.5, 1e-6);   // (0.3^2 + 0) / 2
  p.sum().backward();
  // d/dmu = 2 (|mu| - b) sign(mu) / A beyond the bound, 0 inside.
  EXPECT_NEAR(mu.grad()[0][0].item<double>(), 0.5, 1e-6);
  EXPECT_NEAR(mu.grad()[1][0].item<double>(), -0.3, 1e-6);
  EXPECT_EQ(mu.grad()[0][1].item<double>(), 0.0);
  EXPECT_EQ(mu.grad()[1][1].item<double>(), 0.0);
}

namespace {
// The batch mean of the policy's mean before and after one update with zero advantages,
// starting from means near `init_mean`.
std::pair<double, double> mean_before_after(const std::string& algo, double init_mean,
                                            double coef) {
  torch::set_num_threads(1);
  const EnvSpec spec = tiny_spec(2, 1);
  torch::manual_seed(0);
  PolicyConfig pc;
  pc.hidden = {4};
  pc.normalize_obs = false;
  pc.last_layer_scale = 1e-3;
  pc.init_mean = init_mean;
  GaussianPolicy policy(pc, spec);
  UpdateData d = tiny_batch(policy);
  d.advantages = torch::zeros_like(d.advantages);
  AlgoConfig cfg;
  cfg.name = algo;
  cfg.learning_rate = 0.01;
  cfg.mean_bound_coef = coef;
  cfg.mean_bound = 1.0;
  const auto batch_mean = [&] {
    torch::NoGradGuard g;
    return policy->dist(d.obs).mean.mean().item<double>();
  };
  const double before = batch_mean();
  std::unique_ptr<Algorithm> a = make_algorithm(cfg, policy);
  a->update(policy, d);
  return {before, batch_mean()};
}
}  // namespace

TEST(MeanBoundPenalty, PullsAMeanBeyondTheBoundBackAndLeavesOneInsideAlone) {
  for (const std::string algo : {"ppo_clip", "vpg"}) {
    const auto [b_out, a_out] = mean_before_after(algo, 2.0, 1.0);
    EXPECT_NEAR(b_out, 2.0, 0.05) << algo;
    EXPECT_LT(a_out, b_out - 1e-3) << algo << ": the mean beyond the bound moves back";
    const auto [b_in, a_in] = mean_before_after(algo, 0.5, 1.0);
    EXPECT_NEAR(a_in, b_in, 1e-7) << algo << ": inside the box the penalty is zero";
    const auto [b_off, a_off] = mean_before_after(algo, 2.0, 0.0);
    EXPECT_NEAR(a_off, b_off, 1e-7) << algo << ": without the penalty nothing moves";
  }
}
