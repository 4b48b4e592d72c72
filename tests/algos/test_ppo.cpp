// PPO: the clipped loss and its gradient vanish outside the clip region as expected, and the
// penalty variant keeps its KL within the bound.
#include <gtest/gtest.h>

#include "algos/ppo_clip.hpp"
#include "algos/ppo_penalty.hpp"
#include "algo_fixtures.hpp"

using namespace lwrl;
using namespace lwrl::testing;

namespace {
// d loss / d log pi for one sample with ratio r = exp(logp - old) and advantage A.
double grad_at(double log_ratio, double adv, double clip) {
  torch::Tensor logp = torch::tensor({log_ratio}, torch::requires_grad());
  const torch::Tensor old = torch::zeros({1});
  const torch::Tensor loss = ppo_clip_loss(logp, old, torch::tensor({adv}), clip);
  loss.backward();
  return logp.grad().item<double>();
}
}  // namespace

TEST(PpoClipLoss, GradientVanishesOutsideTheClipRegion) {
  const double c = 0.2;
  // A > 0: clipped above 1 + c, so r = 1.5 gives no gradient; r = 0.5 still does.
  EXPECT_EQ(grad_at(std::log(1.5), 1.0, c), 0.0);
  EXPECT_NEAR(grad_at(std::log(0.5), 1.0, c), -0.5, 1e-6);  // -A r
  // A < 0: clipped below 1 - c, so r = 0.5 gives no gradient; r = 1.5 still does.
  EXPECT_EQ(grad_at(std::log(0.5), -1.0, c), 0.0);
  EXPECT_NEAR(grad_at(std::log(1.5), -1.0, c), 1.5, 1e-6);
  // Inside the region it is the plain surrogate: -A r.
  EXPECT_NEAR(grad_at(std::log(1.1), 2.0, c), -2.2, 1e-6);
}

TEST(PpoClipLoss, ValueMatchesTheDefinition) {
  const torch::Tensor logp = torch::log(torch::tensor({1.5, 0.5, 1.1}));
  const torch::Tensor adv = torch::tensor({1.0, -1.0, 2.0});
  const double loss = ppo_clip_loss(logp, torch::zeros({3}), adv, 0.2).item<double>();
  // min(1.5, 1.2) = 1.2; min(-0.5, -0.8) = -0.8; min(2.2, 2.2) = 2.2  -> -(2.6)/3
  EXPECT_NEAR(loss, -(1.2 - 0.8 + 2.2) / 3.0, 1e-6);
}

TEST(PpoPenalty, KeepsTheKlWithinTheBound) {
  torch::set_num_threads(1);
  const EnvSpec spec = tiny_spec(2, 1);
  GaussianPolicy policy = tiny_policy(spec);
  UpdateData d = tiny_batch(policy);
  AlgoConfig cfg;
  cfg.name = "ppo_penalty";
  cfg.step_size = 0.01;
  PpoPenalty ppo(cfg);
  const UpdateStats s = ppo.update(policy, d);
  EXPECT_LE(s.at("MeanKL"), 0.01);
  EXPECT_LT(s.at("LossAfter"), s.at("LossBefore"));
}
