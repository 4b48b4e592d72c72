// NPO (TRPO, TNPG): the Fisher-vector product equals the explicit Hessian of the mean KL on a
// tiny network; a TRPO step respects the KL bound and does not worsen the surrogate.
#include <gtest/gtest.h>

#include "algos/flat_params.hpp"
#include "algos/npo.hpp"
#include "algo_fixtures.hpp"

using namespace lwrl;
using namespace lwrl::testing;

TEST(FisherVectorProduct, EqualsExplicitHessianOfMeanKl) {
  torch::set_num_threads(1);
  const EnvSpec spec = tiny_spec(2, 2);
  GaussianPolicy policy = tiny_policy(spec, {3});
  UpdateData d = tiny_batch(policy, 32);
  const auto params = policy->trainable_parameters();
  const int64_t n = get_flat_params(params).numel();
  // Explicit Hessian of mean KL(old || theta) at theta = theta_old, row by row.
  const torch::Tensor kl = mean_kl(d.old_dist, policy->dist(d.obs));
  const torch::Tensor g = flat_grad(kl, params, /*create_graph=*/true);
  torch::Tensor H = torch::empty({n, n});
  for (int64_t i = 0; i < n; ++i) H[i] = flat_grad(g[i], params, false, true);
  const FisherVectorProduct fvp(policy, d.obs, d.old_dist, params, 0.0);
  torch::manual_seed(4);
  for (int k = 0; k < 5; ++k) {
    const torch::Tensor v = torch::randn({n});
    const torch::Tensor expected = H.matmul(v);
    EXPECT_LT((fvp(v) - expected).abs().max().item<double>(),
              1e-5 * (1 + expected.abs().max().item<double>()));
  }
  // The Fisher matrix is symmetric positive semi-definite.
  EXPECT_LT((H - H.t()).abs().max().item<double>(), 1e-5);
  EXPECT_GT(torch::linalg_eigvalsh(H.to(torch::kFloat64)).min().item<double>(), -1e-6);
  // Damping adds lambda v.
  const FisherVectorProduct damped(policy, d.obs, d.old_dist, params, 0.5);
  const torch::Tensor v = torch::randn({n});
  EXPECT_LT((damped(v) - fvp(v) - 0.5 * v).abs().max().item<double>(), 1e-5);
}

TEST(Trpo, StepStaysWithinKlBoundAndImprovesSurrogate) {
  torch::set_num_threads(1);
  const EnvSpec spec = tiny_spec(2, 1);
  for (double delta : {0.001, 0.01, 0.05}) {
    GaussianPolicy policy = tiny_policy(spec);
    UpdateData d = tiny_batch(policy);
    AlgoConfig cfg;
    cfg.name = "trpo";
    cfg.step_size = delta;
    Npo trpo(cfg);
    double before;
    {
      torch::NoGradGuard g;
      before = surrogate_loss(policy, policy->dist(d.obs), d, 0.0).item<double>();
    }
    const UpdateStats s = trpo.update(policy, d);
    torch::NoGradGuard g;
    const GaussianDist after = policy->dist(d.obs);
    const double kl = mean_kl(d.old_dist, after).item<double>();
    const double loss = surrogate_loss(policy, after, d, 0.0).item<double>();
    EXPECT_LE(kl, delta) << "delta " << delta;
    EXPECT_LE(loss, before);
    EXPECT_EQ(s.at("StepAccepted"), 1.0);
    EXPECT_GT(kl, 0.1 * delta);  // the step uses the trust region, it is not a no-op
  }
}

TEST(Trpo, RejectedStepRestoresTheOldParameters) {
  torch::set_num_threads(1);
  const EnvSpec spec = tiny_spec(2, 1);
  GaussianPolicy policy = tiny_policy(spec);
  UpdateData d = tiny_batch(policy);
  d.advantages = torch::zeros_like(d.advantages);  // nothing to improve: every step is rejected
  AlgoConfig cfg;
  cfg.name = "trpo";
  Npo trpo(cfg);
  const torch::Tensor theta0 = get_flat_params(policy->trainable_parameters());
  const UpdateStats s = trpo.update(policy, d);
  EXPECT_EQ(s.at("StepAccepted"), 0.0);
  EXPECT_TRUE(torch::equal(theta0, get_flat_params(policy->trainable_parameters())));
}
