// NPO (TRPO, TNPG): the Fisher-vector product equals the explicit Hessian of the mean KL on a
// tiny network; a TRPO step respects the KL bound and does not worsen the surrogate; a step
// that fails the line search is rejected (garage's rule, which TNPG follows); the subsampled
// Fisher-vector products use every k-th row.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <tuple>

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
      before = surrogate_loss(policy, policy->dist(d.obs), d, AlgoConfig{}).item<double>();
    }
    const UpdateStats s = trpo.update(policy, d);
    torch::NoGradGuard g;
    const GaussianDist after = policy->dist(d.obs);
    const double kl = mean_kl(d.old_dist, after).item<double>();
    const double loss = surrogate_loss(policy, after, d, AlgoConfig{}).item<double>();
    EXPECT_LE(kl, delta) << "delta " << delta;
    EXPECT_LE(loss, before);
    EXPECT_EQ(s.at("StepAccepted"), 1.0);
    EXPECT_GT(kl, 0.1 * delta);  // the step uses the trust region, it is not a no-op
  }
}

namespace {
// Advantages of one sign: the surrogate -mean(r A) rewards raising the likelihood of every
// sampled action, so a natural step of a huge KL length (step_size 1e4) shrinks the std until
// most samples are improbable: a real step that makes the surrogate worse (or not finite).
UpdateData overshooting_batch(GaussianPolicy& policy) {
  UpdateData d = tiny_batch(policy);
  d.advantages = torch::ones_like(d.advantages);
  return d;
}
AlgoConfig one_natural_step(const std::string& name) {
  AlgoConfig cfg;
  cfg.name = name;
  cfg.step_size = 1e4;
  cfg.max_backtracks = 1;
  return cfg;
}
}  // namespace

TEST(Trpo, RejectedStepRestoresTheOldParameters) {
  torch::set_num_threads(1);
  const EnvSpec spec = tiny_spec(2, 1);
  GaussianPolicy policy = tiny_policy(spec);
  const UpdateData d = overshooting_batch(policy);
  Npo trpo(one_natural_step("trpo"));
  const torch::Tensor theta0 = get_flat_params(policy->trainable_parameters());
  const UpdateStats s = trpo.update(policy, d);
  EXPECT_GT(s.at("InitialStepSize"), 0.0);  // a step was computed and tried
  EXPECT_EQ(s.at("StepAccepted"), 0.0);
  EXPECT_EQ(s.at("LossAfter"), s.at("LossBefore"));
  EXPECT_TRUE(torch::equal(theta0, get_flat_params(policy->trainable_parameters())));
  // The same step taken without the test really makes the surrogate worse: the rejection
  // above was needed.
  GaussianPolicy taken = tiny_policy(spec);
  AlgoConfig cfg = one_natural_step("trpo");
  cfg.accept_violation = true;
  Npo keep(cfg);
  const UpdateStats k = keep.update(taken, d);
  EXPECT_FALSE(torch::equal(theta0, get_flat_params(taken->trainable_parameters())));
  EXPECT_TRUE(!std::isfinite(k.at("LossAfter")) || k.at("LossAfter") >= k.at("LossBefore"))
      << k.at("LossAfter") << " vs " << k.at("LossBefore");
}

// TNPG as garage defines it: one natural step (max_backtracks 1), kept exactly when it improves
// the surrogate within the KL bound (measured here on the step taken with accept_violation);
// accept_violation keeps a finite failing step.
TEST(Tnpg, FollowsGarageOneStepKeptOnlyWhenItImproves) {
  torch::set_num_threads(1);
  const EnvSpec spec = tiny_spec(2, 1);
  const Config c = Config::from_string("algo:\n  name: tnpg\n", "t.yaml");
  const AlgoConfig tnpg_cfg = AlgoConfig::read(c.section("algo"));
  ASSERT_EQ(tnpg_cfg.max_backtracks, 1);
  ASSERT_FALSE(tnpg_cfg.accept_violation);
  int accepted = 0, rejected = 0;
  // (step_size, damping, advantages of one sign): a damped small step, an undamped one, and
  // an overshooting one.
  for (const auto& [delta, damping, one_sign] :
       {std::tuple{1e-3, 0.1, false}, std::tuple{1e-2, 1e-5, false}, std::tuple{1e4, 1e-5, true}}) {
    AlgoConfig cfg = tnpg_cfg;
    cfg.step_size = delta;
    cfg.cg_damping = damping;
    GaussianPolicy probe = tiny_policy(spec);
    const UpdateData d = one_sign ? overshooting_batch(probe) : tiny_batch(probe);
    const torch::Tensor theta0 = get_flat_params(probe->trainable_parameters());
    double loss0;
    {
      torch::NoGradGuard g;
      loss0 = surrogate_loss(probe, probe->dist(d.obs), d, AlgoConfig{}).item<double>();
    }
    AlgoConfig take = cfg;
    take.accept_violation = true;
    Npo(take).update(probe, d);  // the natural step, kept whatever it does
    const torch::Tensor stepped = get_flat_params(probe->trainable_parameters());
    double loss1, kl1;
    {
      torch::NoGradGuard g;
      const GaussianDist after = probe->dist(d.obs);
      loss1 = surrogate_loss(probe, after, d, AlgoConfig{}).item<double>();
      kl1 = mean_kl(d.old_dist, after).item<double>();
    }
    const bool improves = std::isfinite(loss1) && std::isfinite(kl1) && loss1 < loss0 && kl1 <= delta;
    GaussianPolicy policy = tiny_policy(spec);
    const UpdateStats s = Npo(cfg).update(policy, d);
    const torch::Tensor theta = get_flat_params(policy->trainable_parameters());
    EXPECT_EQ(s.at("StepAccepted"), improves ? 1.0 : 0.0) << "delta " << delta;
    EXPECT_TRUE(torch::equal(theta, improves ? stepped : theta0)) << "delta " << delta;
    (improves ? accepted : rejected)++;
  }
  EXPECT_GT(accepted, 0);  // both branches were exercised
  EXPECT_GT(rejected, 0);
}

TEST(Npo, NonFiniteStepIsRejectedEvenWithAcceptViolation) {
  torch::set_num_threads(1);
  const EnvSpec spec = tiny_spec(2, 1);
  GaussianPolicy policy = tiny_policy(spec);
  AlgoConfig cfg = one_natural_step("tnpg");
  cfg.step_size = std::numeric_limits<double>::infinity();  // a step to infinite parameters
  cfg.accept_violation = true;
  Npo npo(cfg);
  const torch::Tensor theta0 = get_flat_params(policy->trainable_parameters());
  const UpdateStats s = npo.update(policy, overshooting_batch(policy));
  EXPECT_EQ(s.at("StepAccepted"), 0.0);
  EXPECT_TRUE(std::isfinite(s.at("LossAfter")));
  EXPECT_TRUE(torch::equal(theta0, get_flat_params(policy->trainable_parameters())));
}

// Fisher-vector products on every k-th sample (rllab's subsample_factor): the natural step is
// H_k^-1 g with H_k the explicit Hessian of the mean KL over rows 0, k, 2k, ... and its length
// sqrt(2 delta / x^T H_k x).
TEST(Npo, FvpSubsampleUsesEveryKthSample) {
  torch::set_num_threads(1);
  const EnvSpec spec = tiny_spec(2, 1);
  const double delta = 0.01, damping = 1e-3;
  auto step_length = [&](int k) {
    GaussianPolicy policy = tiny_policy(spec, {3});
    UpdateData d = tiny_batch(policy, 64);
    std::vector<torch::Tensor> params;
    for (const auto& p : policy->trainable_parameters()) params.push_back(p);
    const int64_t n = get_flat_params(params).numel();
    const torch::Tensor rows = torch::arange(0, d.obs.size(0), k);
    const GaussianDist old_k{d.old_dist.mean.index_select(0, rows),
                             d.old_dist.log_std.index_select(0, rows)};
    const torch::Tensor kl = mean_kl(old_k, policy->dist(d.obs.index_select(0, rows)));
    const torch::Tensor gk = flat_grad(kl, params, /*create_graph=*/true);
    torch::Tensor H = torch::empty({n, n});
    for (int64_t i = 0; i < n; ++i) H[i] = flat_grad(gk[i], params, false, true);
    H = (H + damping * torch::eye(n)).to(torch::kFloat64);
    const torch::Tensor g =
        flat_grad(surrogate_loss(policy, policy->dist(d.obs), d, AlgoConfig{}), params).to(torch::kFloat64);
    const torch::Tensor x = torch::linalg_solve(H, g.unsqueeze(1)).squeeze(1);
    const double expected = std::sqrt(2 * delta / x.dot(H.matmul(x)).item<double>());
    AlgoConfig cfg;
    cfg.name = "trpo";
    cfg.step_size = delta;
    cfg.cg_damping = damping;
    cfg.cg_iters = static_cast<int>(4 * n);  // CG solves the small system exactly
    cfg.fvp_subsample = k;
    Npo npo(cfg);
    const double got = npo.update(policy, d).at("InitialStepSize");
    return std::make_pair(got, expected);
  };
  const auto [full, full_expected] = step_length(1);
  const auto [sub, sub_expected] = step_length(4);
  EXPECT_NEAR(full, full_expected, 1e-2 * full_expected);
  EXPECT_NEAR(sub, sub_expected, 1e-2 * sub_expected);
  EXPECT_GT(std::abs(sub_expected - full_expected), 0.05 * full_expected);  // k matters here
}

// With MWR heads the surrogate carries alpha/2 sum_j ||W_j - W_0||^2 (+ biases); the metric of
// CG adds its Hessian, which for the parameters inside the trust region (W_0 is outside) is
// alpha on every W_j and b_j entry and 0 on the encoder: checked against that closed form.
TEST(FisherVectorProduct, AddsTheCurvatureOfTheMwrPenalty) {
  torch::set_num_threads(1);
  EnvSpec spec;
  spec.name = "corridor";
  spec.observation = Box::unbounded({12, 3});
  spec.action = Box::uniform({3}, 100.f, 900.f);
  spec.controlled_cells = {2, 6, 9};
  PolicyConfig c;
  c.network = "conv";
  c.channels = {4, 4};
  c.kernels = {3, 3};
  c.heads = "mwr";
  c.mwr_alpha = 2.5;
  torch::manual_seed(2);
  GaussianPolicy policy(c, spec);
  {  // heads away from their reference, so that the penalty is not at its minimum
    torch::NoGradGuard g;
    policy->heads->mean_weight.add_(torch::randn_like(policy->heads->mean_weight));
  }
  const torch::Tensor obs = torch::randn({16, 12, 3});
  GaussianDist old = policy->dist(obs);
  old = {old.mean.detach(), old.log_std.detach()};
  std::vector<torch::Tensor> params;
  std::vector<torch::Tensor> mask;
  for (const auto& kv : policy->named_parameters()) {
    if (kv.key().find("ref_") != std::string::npos) continue;  // W_0: outside the trust region
    params.push_back(kv.value());
    const bool head = kv.key() == "heads.mean_weight" || kv.key() == "heads.mean_bias";
    mask.push_back(torch::full({kv.value().numel()}, head ? 1.f : 0.f));
  }
  const torch::Tensor m = torch::cat(mask);
  ASSERT_GT(m.sum().item<float>(), 0.f);
  const FisherVectorProduct fisher(policy, obs, old, params, 0.1);
  const FisherVectorProduct with_penalty(policy, obs, old, params, 0.1, {}, 0,
                                         policy->regularizer());
  torch::manual_seed(5);
  for (int k = 0; k < 3; ++k) {
    const torch::Tensor v = torch::randn({m.numel()});
    EXPECT_LT((with_penalty(v) - fisher(v) - 2.5 * m * v).abs().max().item<double>(), 1e-5);
  }
}
