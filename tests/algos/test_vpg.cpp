// VPG: LossBefore and LossAfter are the same objective, -mean(log pi(a|s) A) - c_H mean(H),
// evaluated by hand at the parameters before and after the step.
#include <gtest/gtest.h>

#include "algos/vpg.hpp"
#include "algo_fixtures.hpp"

using namespace lwrl;
using namespace lwrl::testing;

namespace {
double objective(GaussianPolicy& policy, const UpdateData& d, double c_h) {
  torch::NoGradGuard g;
  const GaussianDist dist = policy->dist(d.obs);
  const torch::Tensor logp = GaussianPolicyImpl::log_prob(dist, d.actions);
  return (-(logp * d.advantages).mean() - c_h * GaussianPolicyImpl::entropy(dist).mean())
      .item<double>();
}
}  // namespace

TEST(Vpg, LossesBeforeAndAfterIncludeTheEntropyBonus) {
  torch::set_num_threads(1);
  for (double c_h : {0.0, 0.5}) {
    const EnvSpec spec = tiny_spec(2, 1);
    GaussianPolicy policy = tiny_policy(spec);
    const UpdateData d = tiny_batch(policy);
    AlgoConfig cfg;
    cfg.name = "vpg";
    cfg.learning_rate = 0.05;
    cfg.entropy_coef = c_h;
    Vpg vpg(cfg, policy);
    const double before = objective(policy, d, c_h);
    const UpdateStats s = vpg.update(policy, d);
    const double after = objective(policy, d, c_h);
    EXPECT_NEAR(s.at("LossBefore"), before, 1e-5) << "c_H " << c_h;
    EXPECT_NEAR(s.at("LossAfter"), after, 1e-5) << "c_H " << c_h;
    EXPECT_NEAR(s.at("dLoss"), before - after, 1e-5) << "c_H " << c_h;
    EXPECT_GT(std::abs(before - after), 1e-4);  // the step moved the objective
  }
}
