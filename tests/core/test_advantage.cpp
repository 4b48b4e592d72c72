// GAE and discounted sums against values computed by hand (gamma = lambda = 0.5).
#include <gtest/gtest.h>

#include "core/advantage.hpp"

using namespace lwrl;

namespace {
struct Case {
  std::vector<float> r{1, 2, 3}, v{0.5f, 1.0f, 1.5f}, fv{0, 0, 0}, last{2.0f};
  std::vector<uint8_t> term{0, 0, 0}, trunc{0, 0, 0};
  std::vector<float> adv = std::vector<float>(3), ret = std::vector<float>(3);
  void run(double gamma = 0.5, double lambda = 0.5) {
    GaeBatch b;
    b.T = 3; b.N = 1;
    b.rewards = r; b.values = v; b.final_values = fv; b.terminated = term;
    b.truncated = trunc; b.last_values = last;
    compute_gae(b, gamma, lambda, adv, ret);
  }
};
}  // namespace

TEST(Gae, BootstrapsFromLastValueWhenNotDone) {
  Case c;
  c.run();
  // delta = [1.0, 1.75, 2.5]; A2 = 2.5, A1 = 1.75 + .25*2.5, A0 = 1 + .25*A1
  EXPECT_FLOAT_EQ(c.adv[2], 2.5f);
  EXPECT_FLOAT_EQ(c.adv[1], 2.375f);
  EXPECT_FLOAT_EQ(c.adv[0], 1.59375f);
  EXPECT_FLOAT_EQ(c.ret[0], 1.59375f + 0.5f);
}

TEST(Gae, TerminatedStepDoesNotBootstrap) {
  Case c;
  c.term[2] = 1;
  c.run();
  EXPECT_FLOAT_EQ(c.adv[2], 1.5f);      // 3 - 1.5
  EXPECT_FLOAT_EQ(c.adv[1], 2.125f);    // 1.75 + .25*1.5
  EXPECT_FLOAT_EQ(c.adv[0], 1.53125f);  // 1 + .25*2.125
}

TEST(Gae, TruncatedStepBootstrapsFromFinalObservation) {
  Case c;
  c.trunc[2] = 1;
  c.fv[2] = 4.0f;
  c.run();
  EXPECT_FLOAT_EQ(c.adv[2], 3.5f);      // 3 + .5*4 - 1.5
  EXPECT_FLOAT_EQ(c.adv[1], 2.625f);    // 1.75 + .25*3.5
  EXPECT_FLOAT_EQ(c.adv[0], 1.65625f);  // 1 + .25*2.625
}

TEST(Gae, EpisodeBoundaryInsideTheBatchCutsTheRecursion) {
  Case c;
  c.term[0] = 1;  // the next step belongs to a new episode
  c.run();
  EXPECT_FLOAT_EQ(c.adv[0], 0.5f);  // 1 - 0.5, nothing carried from t = 1
  EXPECT_FLOAT_EQ(c.adv[1], 2.375f);
  EXPECT_FLOAT_EQ(c.adv[2], 2.5f);
}

TEST(Gae, LambdaOneWithZeroValuesGivesDiscountedReturns) {
  Case c;
  c.v = {0, 0, 0};
  c.last = {0};
  c.run(0.9, 1.0);
  std::vector<double> r{1, 2, 3};
  auto expect = discount_cumsum(r, 0.9);
  for (int t = 0; t < 3; ++t) EXPECT_NEAR(c.adv[t], expect[t], 1e-6);
}

TEST(Gae, InterleavedEnvsAreIndependent) {
  // Two envs, time-major: env 0 terminates at t=0, env 1 never.
  std::vector<float> r{1, 1, 1, 1}, v{0, 0, 0, 0}, fv(4, 0), last{0, 10};
  std::vector<uint8_t> term{1, 0, 0, 0}, trunc(4, 0);
  std::vector<float> adv(4), ret(4);
  GaeBatch b;
  b.T = 2; b.N = 2;
  b.rewards = r; b.values = v; b.final_values = fv; b.terminated = term; b.truncated = trunc;
  b.last_values = last;
  compute_gae(b, 1.0, 1.0, adv, ret);
  EXPECT_FLOAT_EQ(adv[0], 1.0f);   // env 0, t 0: terminal
  EXPECT_FLOAT_EQ(adv[2], 1.0f);   // env 0, t 1: 1 + V_last(0)
  EXPECT_FLOAT_EQ(adv[3], 11.0f);  // env 1, t 1: 1 + 10
  EXPECT_FLOAT_EQ(adv[1], 12.0f);  // env 1, t 0: 1 + 11
}

TEST(DiscountCumsum, HandComputed) {
  std::vector<double> x{1, 0, 2};
  auto y = discount_cumsum(x, 0.5);
  EXPECT_DOUBLE_EQ(y[2], 2.0);
  EXPECT_DOUBLE_EQ(y[1], 1.0);
  EXPECT_DOUBLE_EQ(y[0], 1.5);
  EXPECT_TRUE(discount_cumsum(std::vector<double>{}, 0.9).empty());
}
