// RampHeads: the per-ramp output reads the features at its cell; MWR penalty value and gradient
// against alpha/2 sum ||W_j - W_0||^2 computed by hand; alpha = 0 gives no gradient; a large
// alpha pulls the heads together; `shared` has one head whatever the ramp count.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "nets/ramp_heads.hpp"

using namespace lwrl;
using V = std::vector<int>;

namespace {
int64_t count_params(torch::nn::Module& m) {
  int64_t n = 0;
  for (auto& p : m.parameters()) n += p.numel();
  return n;
}
}  // namespace

TEST(RampHeads, OutputIsDotProductAtTheRampCell) {
  torch::set_num_threads(1);
  torch::manual_seed(1);
  RampHeads h(4, V{1, 5, 8}, HeadSharing::independent, 0.0, false, 1.0);
  const auto x = torch::randn({2, 4, 10});
  torch::NoGradGuard ng;
  const auto y = h->forward(x).mean;
  ASSERT_EQ(y.sizes(), (std::vector<int64_t>{2, 3}));
  const int cells[3] = {1, 5, 8};
  for (int b = 0; b < 2; ++b)
    for (int j = 0; j < 3; ++j) {
      double expect = h->mean_bias[j].item<double>();
      for (int k = 0; k < 4; ++k)
        expect += h->mean_weight[j][k].item<double>() * x[b][k][cells[j]].item<double>();
      EXPECT_NEAR(y[b][j].item<double>(), expect, 1e-5);
    }
}

TEST(RampHeads, SharedHasOneHeadWhateverTheRampCount) {
  RampHeads few(8, V{0, 3}, HeadSharing::shared);
  RampHeads many(8, V{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, HeadSharing::shared);
  EXPECT_EQ(count_params(*few), 8 + 1);
  EXPECT_EQ(count_params(*many), 8 + 1);
  RampHeads ind(8, V{0, 1, 2, 3, 4}, HeadSharing::independent);
  EXPECT_EQ(count_params(*ind), 5 * (8 + 1));
  RampHeads mwr(8, V{0, 1, 2, 3, 4}, HeadSharing::mwr);
  EXPECT_EQ(count_params(*mwr), 6 * (8 + 1));  // W_1..W_5 and the reference W_0
  EXPECT_EQ(few->mwr_penalty().item<double>(), 0.0);
  EXPECT_THROW(parse_head_sharing("mixed"), InputError);
}

TEST(RampHeads, MwrPenaltyValueAndGradientMatchTheFormula) {
  torch::manual_seed(2);
  const double alpha = 0.7;
  RampHeads h(6, V{0, 2, 4, 7}, HeadSharing::mwr, alpha, false, 1.0);
  {
    torch::NoGradGuard ng;  // move the biases and W_0 off their initial values
    h->mean_bias.copy_(torch::randn({4}));
    h->ref_mean_weight.add_(torch::randn({6}));
  }
  const auto W = h->mean_weight.detach().to(torch::kFloat64);
  const auto W0 = h->ref_mean_weight.detach().to(torch::kFloat64);
  const auto b = h->mean_bias.detach().to(torch::kFloat64);
  const double b0 = h->ref_mean_bias.item<double>();
  double expect = 0.0;
  for (int j = 0; j < 4; ++j) {
    for (int k = 0; k < 6; ++k) expect += std::pow(W[j][k].item<double>() - W0[k].item<double>(), 2);
    expect += std::pow(b[j].item<double>() - b0, 2);
  }
  expect *= alpha / 2;
  auto pen = h->mwr_penalty();
  EXPECT_NEAR(pen.item<double>(), expect, 1e-5 * (1 + expect));
  pen.backward();
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 6; ++k) {
      const double g = alpha * (W[j][k].item<double>() - W0[k].item<double>());
      EXPECT_NEAR(h->mean_weight.grad()[j][k].item<double>(), g, 1e-5);
    }
  for (int k = 0; k < 6; ++k) {  // d/dW_0 = -alpha sum_j (W_j - W_0)
    double g = 0;
    for (int j = 0; j < 4; ++j) g -= alpha * (W[j][k].item<double>() - W0[k].item<double>());
    EXPECT_NEAR(h->ref_mean_weight.grad()[k].item<double>(), g, 1e-5);
  }
}

TEST(RampHeads, ZeroAlphaGivesZeroPenaltyGradient) {
  torch::manual_seed(4);
  RampHeads h(5, V{0, 1, 2}, HeadSharing::mwr, 0.0, true, 1.0);
  auto pen = h->mwr_penalty();
  pen.backward();
  EXPECT_EQ(pen.item<double>(), 0.0);
  for (auto& p : h->parameters()) {
    ASSERT_TRUE(p.grad().defined());
    EXPECT_EQ(p.grad().abs().max().item<double>(), 0.0);
  }
}

TEST(RampHeads, LargeAlphaDrivesTheHeadsTogether) {
  torch::set_num_threads(1);
  torch::manual_seed(5);
  const std::vector<int> cells{1, 3, 5, 7, 9, 11};
  // Each ramp j is fitted to its own target c_j; MWR with a large alpha must keep the heads
  // (nearly) equal, while with alpha = 0 they drift apart.
  auto spread_after_training = [&](double alpha) {
    RampHeads h(4, cells, HeadSharing::mwr, alpha, false, 1.0);
    {
      torch::NoGradGuard ng;
      h->mean_weight.copy_(torch::randn({6, 4}));  // heads start far apart
    }
    torch::optim::SGD opt(h->parameters(), torch::optim::SGDOptions(0.01));
    const auto x = torch::randn({64, 4, 12});
    const auto target = torch::linspace(-1, 1, 6).unsqueeze(0).expand({64, 6}) *
                        x.index_select(2, torch::tensor({1, 3, 5, 7, 9, 11})).sum(1);
    for (int it = 0; it < 300; ++it) {
      opt.zero_grad();
      auto loss = (h->forward(x).mean - target).pow(2).mean() + h->mwr_penalty();
      loss.backward();
      opt.step();
    }
    return (h->mean_weight - h->mean_weight.mean(0, true)).abs().max().item<double>();
  };
  const double free = spread_after_training(0.0), tied = spread_after_training(10.0);
  EXPECT_GT(free, 0.3);
  // At equilibrium the spread shrinks by about curvature / (curvature + alpha) = 0.33 / 10.33.
  EXPECT_LT(tied, 0.1 * free);
}
