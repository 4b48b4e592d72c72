// PPO: the clipped loss and its gradient vanish outside the clip region as expected; one
// PpoClip::update step equals Adam's first step on the clipped gradient of the standardised
// minibatch, stops early on KL and draws its shuffles from the seed; the penalty variant keeps
// its KL (computed here from the two parameter sets) within the bound.
#include <gtest/gtest.h>

#include "algos/flat_params.hpp"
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

namespace {
// KL(pi_theta0 || pi_theta1) on the batch, from the two parameter vectors.
double kl_between(GaussianPolicy& policy, const torch::Tensor& theta0, const torch::Tensor& theta1,
                  const torch::Tensor& obs) {
  const auto params = policy->trainable_parameters();
  const torch::Tensor keep = get_flat_params(params);
  torch::NoGradGuard g;
  set_flat_params(params, theta0);
  const GaussianDist d0 = policy->dist(obs);
  const GaussianDist p0{d0.mean.clone(), d0.log_std.clone()};
  set_flat_params(params, theta1);
  const double kl = GaussianPolicyImpl::kl(p0, policy->dist(obs)).mean().item<double>();
  set_flat_params(params, keep);
  return kl;
}

AlgoConfig ppo_clip_config() {
  AlgoConfig cfg;
  cfg.name = "ppo_clip";
  cfg.learning_rate = 1e-2;
  return cfg;
}

torch::Tensor params_after(const AlgoConfig& cfg, UpdateData d, UpdateStats* stats = nullptr) {
  const EnvSpec spec = tiny_spec(2, 1);
  GaussianPolicy policy = tiny_policy(spec);
  if (!d.obs.defined()) d = tiny_batch(policy);
  PpoClip ppo(cfg, policy);
  const UpdateStats s = ppo.update(policy, d);
  if (stats) *stats = s;
  return get_flat_params(policy->trainable_parameters());
}
}  // namespace

TEST(PpoPenalty, KeepsTheKlWithinTheBound) {
  torch::set_num_threads(1);
  const EnvSpec spec = tiny_spec(2, 1);
  GaussianPolicy policy = tiny_policy(spec);
  UpdateData d = tiny_batch(policy);
  AlgoConfig cfg;
  cfg.name = "ppo_penalty";
  cfg.step_size = 0.01;
  PpoPenalty ppo(cfg);
  const torch::Tensor theta0 = get_flat_params(policy->trainable_parameters());
  const UpdateStats s = ppo.update(policy, d);
  const torch::Tensor theta1 = get_flat_params(policy->trainable_parameters());
  const double kl = kl_between(policy, theta0, theta1, d.obs);
  EXPECT_GT(kl, 0.0);  // the step was taken
  EXPECT_LE(kl, 0.01);
  EXPECT_NEAR(s.at("MeanKL"), kl, 1e-6);
  EXPECT_LT(s.at("LossAfter"), s.at("LossBefore"));
}

TEST(PpoPenalty, CountsTheTriesItMade) {
  torch::set_num_threads(1);
  const EnvSpec spec = tiny_spec(2, 1);
  GaussianPolicy policy = tiny_policy(spec);
  UpdateData d = tiny_batch(policy);
  AlgoConfig cfg;
  cfg.name = "ppo_penalty";
  cfg.step_size = 1e-12;  // no penalty can keep the step inside: every try fails
  cfg.initial_penalty = 1.0;
  cfg.max_penalty = 1e6;
  cfg.max_penalty_itr = 3;
  PpoPenalty ppo(cfg);
  const torch::Tensor theta0 = get_flat_params(policy->trainable_parameters());
  const UpdateStats s = ppo.update(policy, d);
  EXPECT_EQ(s.at("PenaltyTries"), 3.0);
  EXPECT_EQ(s.at("Penalty"), 4.0);  // 1 -> 2 -> 4: doubled after each failed try but the last
  EXPECT_EQ(ppo.penalty(), 4.0);    // a failed update does not lower beta for the next one
  EXPECT_EQ(s.at("MeanKL"), 0.0);
  EXPECT_TRUE(torch::equal(theta0, get_flat_params(policy->trainable_parameters())));
  // A first try that succeeds counts one.
  GaussianPolicy p2 = tiny_policy(spec);
  AlgoConfig ok = cfg;
  ok.step_size = 0.05;
  ok.initial_penalty = 1e3;  // a penalty this large keeps the first L-BFGS run inside the bound
  PpoPenalty ppo2(ok);
  const UpdateStats s2 = ppo2.update(p2, tiny_batch(p2));
  EXPECT_EQ(s2.at("PenaltyTries"), 1.0);
  EXPECT_GT(s2.at("MeanKL"), 0.0);
}

// One epoch of one minibatch is one Adam step from zero moments: theta - lr g / (|g| + eps)
// per element, g the gradient of the clipped loss (ratio 1 at the start) on advantages
// standardised over the minibatch, rescaled to norm max_grad_norm when it is longer.
TEST(PpoClipUpdate, OneStepIsAdamOnTheClippedGradientOfStandardisedAdvantages) {
  torch::set_num_threads(1);
  for (double max_norm : {0.0, 1e-3}) {
    AlgoConfig cfg = ppo_clip_config();
    cfg.epochs = 1;
    cfg.minibatches = 1;
    cfg.max_grad_norm = max_norm;
    const EnvSpec spec = tiny_spec(2, 1);
    GaussianPolicy policy = tiny_policy(spec);
    UpdateData d = tiny_batch(policy);
    d.advantages = 3.0 * d.advantages + 2.0;  // the minibatch standardisation undoes this
    const auto params = policy->trainable_parameters();
    const torch::Tensor theta0 = get_flat_params(params);
    const torch::Tensor adv = (d.advantages - d.advantages.mean()) / (d.advantages.std() + 1e-8);
    const torch::Tensor loss =
        -(torch::exp(GaussianPolicyImpl::log_prob(policy->dist(d.obs), d.actions) -
                     d.old_log_probs) * adv).mean();
    torch::Tensor g = flat_grad(loss, params);
    if (max_norm > 0) {
      ASSERT_GT(g.norm().item<double>(), max_norm);  // clipping is active
      g = g * (max_norm / (g.norm().item<double>() + 1e-6));
    }
    const torch::Tensor expected = theta0 - cfg.learning_rate * g / (g.abs() + 1e-5);
    PpoClip ppo(cfg, policy);
    ppo.update(policy, d);
    const torch::Tensor theta1 = get_flat_params(params);
    EXPECT_LT((theta1 - expected).abs().max().item<double>(), 2e-5) << "max_norm " << max_norm;
  }
}

TEST(PpoClipUpdate, MinibatchAdvantageNormalisationMakesTheStepInvariantToScale) {
  torch::set_num_threads(1);
  for (bool normalise : {true, false}) {
    AlgoConfig cfg = ppo_clip_config();
    cfg.epochs = 2;
    cfg.minibatches = 4;
    cfg.normalize_minibatch_advantages = normalise;
    const EnvSpec spec = tiny_spec(2, 1);
    GaussianPolicy p = tiny_policy(spec);
    UpdateData d = tiny_batch(p);
    d.seed = 5;
    UpdateData scaled = d;
    scaled.advantages = 10.0 * d.advantages + 1.0;
    const double diff = (params_after(cfg, d) - params_after(cfg, scaled)).abs().max().item<double>();
    if (normalise) EXPECT_LT(diff, 1e-5);
    else EXPECT_GT(diff, 1e-4);
  }
}

TEST(PpoClipUpdate, StopsTheEpochsOnceKlExceedsTheTarget) {
  torch::set_num_threads(1);
  AlgoConfig one = ppo_clip_config();
  one.epochs = 1;
  AlgoConfig stopped = ppo_clip_config();
  stopped.epochs = 10;
  stopped.target_kl = 1e-9;  // exceeded by the first epoch
  AlgoConfig all = stopped;
  all.target_kl = 0;
  UpdateData d;  // the fixture batch, with the same seed for all three
  UpdateStats s_stopped, s_all;
  const torch::Tensor a = params_after(one, d), b = params_after(stopped, d, &s_stopped),
                      c = params_after(all, d, &s_all);
  EXPECT_EQ(s_stopped.at("Epochs"), 1.0);
  EXPECT_EQ(s_all.at("Epochs"), 10.0);
  EXPECT_TRUE(torch::equal(a, b));
  EXPECT_FALSE(torch::equal(a, c));
}

TEST(PpoClipUpdate, MinibatchShufflesComeFromTheSeed) {
  torch::set_num_threads(1);
  AlgoConfig cfg = ppo_clip_config();
  cfg.epochs = 2;
  cfg.minibatches = 8;
  const EnvSpec spec = tiny_spec(2, 1);
  GaussianPolicy p = tiny_policy(spec);
  UpdateData d = tiny_batch(p);
  UpdateData d1 = d, d2 = d;
  d1.seed = 1;
  d2.seed = 2;
  EXPECT_TRUE(torch::equal(params_after(cfg, d1), params_after(cfg, d1)));
  EXPECT_FALSE(torch::equal(params_after(cfg, d1), params_after(cfg, d2)));
}

// algo.ratio: per_action. The policy that acted is shifted from the current one so that some
// element ratios are outside the clip range; one Adam step (one epoch, one minibatch) must be
// the step on mean_j min(r_j A, clip(r_j) A) computed here element by element, and differ from
// the step of the joint ratio.
TEST(PpoClipUpdate, PerActionRatioClipsEachElementOnItsOwn) {
  torch::set_num_threads(1);
  const EnvSpec spec = tiny_spec(2, 3);
  auto step_of = [&](bool per_action, bool by_hand) {
    AlgoConfig cfg = ppo_clip_config();
    cfg.epochs = 1;
    cfg.minibatches = 1;
    cfg.per_action_ratio = per_action;
    cfg.max_grad_norm = 0;
    GaussianPolicy policy = tiny_policy(spec);
    UpdateData d = tiny_batch(policy);
    {
      torch::NoGradGuard g;
      d.old_dist.mean = d.old_dist.mean + torch::tensor({0.4f, 0.f, -0.3f});
      d.old_log_probs = GaussianPolicyImpl::log_prob(d.old_dist, d.actions);
    }
    const auto params = policy->trainable_parameters();
    const torch::Tensor theta0 = get_flat_params(params);
    if (!by_hand) {
      PpoClip ppo(cfg, policy);
      ppo.update(policy, d);
      return (get_flat_params(params) - theta0).clone();
    }
    const torch::Tensor adv = ((d.advantages - d.advantages.mean()) /
                               (d.advantages.std() + 1e-8)).unsqueeze(1);
    const GaussianDist now = policy->dist(d.obs);
    const double pi = std::acos(-1.0);
    auto log_n = [&](const torch::Tensor& a, const torch::Tensor& mu, const torch::Tensor& ls) {
      return -0.5 * ((a - mu) / torch::exp(ls)).pow(2) - ls - 0.5 * std::log(2 * pi);
    };
    const torch::Tensor r =
        torch::exp(log_n(d.actions, now.mean, now.log_std) -
                   log_n(d.actions, d.old_dist.mean, d.old_dist.log_std));  // [B, 3]
    EXPECT_GT(((r - 1).abs() > 0.2).to(torch::kFloat32).mean().item<double>(), 0.05);
    const torch::Tensor obj = torch::min(r * adv, torch::clamp(r, 0.8, 1.2) * adv).mean(1);
    const torch::Tensor g = flat_grad(-obj.mean(), params);
    return (-cfg.learning_rate * g / (g.abs() + 1e-5)).detach();
  };
  const torch::Tensor expected = step_of(true, true);
  const torch::Tensor per_action = step_of(true, false);
  EXPECT_LT((per_action - expected).abs().max().item<double>(), 2e-5);
  EXPECT_GT((step_of(false, false) - per_action).abs().max().item<double>(), 1e-4);
}
