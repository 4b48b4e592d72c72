// GaussianPolicy: log-prob, entropy and KL against the scalar closed forms (in double, element
// by element), KL(p||p) = 0, sampling statistics, the action-box map, observation
// normalisation, MWR regulariser, and the byte round trip (a foreign blob is an InputError).
#include <gtest/gtest.h>

#include "tests/agents/policies/policy_specs.hpp"

#include <cmath>

#include "agents/policies/gaussian_policy.hpp"
#include "core/error.hpp"
#include "tests/support/test_support.hpp"

using namespace lwrl;

namespace {
EnvSpec mlp_spec() {
  EnvSpec s;
  s.name = "toy";
  s.observation = Box::unbounded({4});
  s.action = Box::uniform({3}, 0.f, 2.f);
  s.action.low[2] = -std::numeric_limits<float>::infinity();  // an unbounded element
  s.action.high[2] = std::numeric_limits<float>::infinity();
  return s;
}
EnvSpec conv_spec() { return lwrl::testing::corridor_spec(); }
GaussianDist random_dist(int b, int a, double scale = 1.0) {
  return {torch::randn({b, a}) * scale, torch::randn({b, a}) * 0.5};
}
}  // namespace

TEST(GaussianPolicy, LogProbEntropyKlMatchClosedForms) {
  torch::manual_seed(7);
  const GaussianDist p = random_dist(5, 3), q = random_dist(5, 3);
  const auto a = torch::randn({5, 3}) * 2;
  const auto lp = GaussianPolicyImpl::log_prob(p, a);
  const auto h = GaussianPolicyImpl::entropy(p);
  const auto kl = GaussianPolicyImpl::kl(p, q);
  const double pi = std::acos(-1.0);
  for (int b = 0; b < 5; ++b) {
    double lp_ref = 0, h_ref = 0, kl_ref = 0;
    for (int i = 0; i < 3; ++i) {
      const double mp = p.mean[b][i].item<double>(), sp = std::exp(p.log_std[b][i].item<double>());
      const double mq = q.mean[b][i].item<double>(), sq = std::exp(q.log_std[b][i].item<double>());
      const double x = a[b][i].item<double>();
      lp_ref += std::log(std::exp(-0.5 * (x - mp) * (x - mp) / (sp * sp)) / (sp * std::sqrt(2 * pi)));
      h_ref += 0.5 * std::log(2 * pi * std::exp(1.0) * sp * sp);
      kl_ref += std::log(sq / sp) + (sp * sp + (mp - mq) * (mp - mq)) / (2 * sq * sq) - 0.5;
    }
    EXPECT_NEAR(lp[b].item<double>(), lp_ref, 1e-4 * (1 + std::abs(lp_ref)));
    EXPECT_NEAR(h[b].item<double>(), h_ref, 1e-5);
    EXPECT_NEAR(kl[b].item<double>(), kl_ref, 1e-4 * (1 + kl_ref));
  }
  EXPECT_LT(GaussianPolicyImpl::kl(p, p).abs().max().item<double>(), 1e-6);
}

TEST(GaussianPolicy, SamplesHaveTheDistributionsMoments) {
  torch::set_num_threads(1);
  torch::manual_seed(0);
  GaussianPolicy pol(PolicyConfig{}, mlp_spec());
  auto gen = at::make_generator<at::CPUGeneratorImpl>(123);
  const int n = 20000;
  const GaussianDist d{torch::tensor({0.5f, -1.f, 2.f}).expand({n, 3}),
                       torch::tensor({0.f, -1.f, 0.5f}).expand({n, 3})};
  const auto s = pol->sample(d, gen);
  const auto m = s.mean(0), sd = s.std(0);
  const float mu[3] = {0.5f, -1.f, 2.f}, sigma[3] = {1.f, std::exp(-1.f), std::exp(0.5f)};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(m[i].item<float>(), mu[i], 4 * sigma[i] / std::sqrt(float(n)));
    EXPECT_NEAR(sd[i].item<float>(), sigma[i], 0.03f * sigma[i]);
  }
  // Monte-Carlo entropy -E[log p(a)] agrees with the closed form.
  EXPECT_NEAR(-GaussianPolicyImpl::log_prob(d, s).mean().item<double>(),
              GaussianPolicyImpl::entropy(d)[0].item<double>(), 0.05);
  // The same generator seed gives the same samples.
  auto g1 = at::make_generator<at::CPUGeneratorImpl>(5), g2 = at::make_generator<at::CPUGeneratorImpl>(5);
  EXPECT_TRUE(torch::equal(pol->sample(d, g1), pol->sample(d, g2)));
}

TEST(GaussianPolicy, ActionBoxMapAndSmallInitialMeans) {
  torch::manual_seed(1);
  GaussianPolicy pol(PolicyConfig{}, mlp_spec());
  const auto env = pol->to_env_action(torch::tensor({{-1.f, 0.f, 5.f}, {3.f, 1.f, -7.f}}));
  EXPECT_FLOAT_EQ(env[0][0].item<float>(), 0.f);
  EXPECT_FLOAT_EQ(env[0][1].item<float>(), 1.f);
  EXPECT_FLOAT_EQ(env[0][2].item<float>(), 5.f);   // identity where unbounded
  EXPECT_FLOAT_EQ(env[1][0].item<float>(), 2.f);   // clipped to the box
  EXPECT_FLOAT_EQ(env[1][1].item<float>(), 2.f);
  EXPECT_FLOAT_EQ(env[1][2].item<float>(), -7.f);
  const auto mean = pol->mean_action(torch::randn({8, 4}));
  EXPECT_EQ(mean.sizes(), (std::vector<int64_t>{8, 3}));
  EXPECT_LT(mean.abs().max().item<float>(), 0.1f);
  const auto d = pol->dist(torch::randn({8, 4}));
  EXPECT_TRUE(torch::allclose(d.log_std, torch::zeros({8, 3})));
}

TEST(GaussianPolicy, LogStdIsClampedToItsMinimum) {
  PolicyConfig c;
  c.min_log_std = -2.0;
  GaussianPolicy pol(c, mlp_spec());
  {
    torch::NoGradGuard ng;
    pol->log_std.fill_(-9.0);
  }
  EXPECT_FLOAT_EQ(pol->dist(torch::zeros({1, 4})).log_std.min().item<float>(), -2.f);
}

TEST(GaussianPolicy, ResetLogStdIsInitLogStdInEveryState) {
  torch::manual_seed(3);
  PolicyConfig c;
  c.init_log_std = -0.8;
  GaussianPolicy mlp(c, mlp_spec());  // one log-std per action element
  {
    torch::NoGradGuard ng;
    mlp->log_std.fill_(-2.5);
  }
  mlp->reset_log_std();
  EXPECT_TRUE(torch::allclose(mlp->dist(torch::randn({5, 4})).log_std, torch::full({5, 3}, -0.8)));

  c.network = "conv";
  c.heads = "mwr";
  c.per_ramp_log_std = true;  // state-dependent: after a trained-looking perturbation it varies
  GaussianPolicy conv(c, conv_spec());
  {
    torch::NoGradGuard ng;
    conv->heads->log_std_weight.normal_(0.0, 1.0);
    conv->heads->ref_log_std_bias.fill_(-3.0);
  }
  const auto obs = torch::rand({6, 20, 3});
  EXPECT_GT(conv->dist(obs).log_std.std().item<double>(), 1e-3);
  conv->reset_log_std();
  EXPECT_TRUE(torch::allclose(conv->dist(obs).log_std, torch::full({6, 4}, -0.8)));
  EXPECT_TRUE(torch::equal(conv->heads->ref_log_std_bias, torch::full({1}, -0.8)));
  EXPECT_EQ(conv->heads->ref_log_std_weight.abs().max().item<float>(), 0.f);
}

TEST(GaussianPolicy, NormalizerUsesRunningStatistics) {
  GaussianPolicy pol(PolicyConfig{}, mlp_spec());
  const auto batch = torch::randn({500, 4}) * 3 + 5;
  pol->update_normalizer(batch);
  const auto z = pol->normalize(batch);
  EXPECT_LT(z.mean(0).abs().max().item<float>(), 1e-4f);
  EXPECT_NEAR(z.std(0, /*unbiased=*/false).mean().item<float>(), 1.f, 1e-3f);
  EXPECT_EQ(pol->obs_stats().count(), 500);
}

TEST(GaussianPolicy, ConvPolicyWithMwrHeads) {
  torch::set_num_threads(1);
  PolicyConfig c;
  c.network = "conv";
  c.heads = "mwr";
  c.mwr_alpha = 2.0;
  GaussianPolicy pol(c, conv_spec());
  const auto d = pol->dist(torch::rand({6, 20, 3}));
  EXPECT_EQ(d.mean.sizes(), (std::vector<int64_t>{6, 4}));
  EXPECT_EQ(d.log_std.sizes(), (std::vector<int64_t>{6, 4}));
  // W_0 is trainable (only the penalty moves it) and the penalty is part of the graph.
  bool has_ref = false;
  for (auto& p : pol->trainable_parameters())
    has_ref |= p.is_same(pol->heads->ref_mean_weight);
  EXPECT_TRUE(has_ref);
  auto r = pol->regularizer();
  r.backward();
  EXPECT_TRUE(pol->heads->ref_mean_weight.grad().defined());

  c.per_ramp_log_std = true;
  GaussianPolicy pr(c, conv_spec());
  EXPECT_FALSE(pr->log_std.defined());
  EXPECT_EQ(pr->dist(torch::rand({2, 20, 3})).log_std.sizes(), (std::vector<int64_t>{2, 4}));

  EnvSpec bad = conv_spec();
  bad.controlled_cells = {1, 2};
  EXPECT_THROW(GaussianPolicy(c, bad), InputError);
  EXPECT_THROW(GaussianPolicy(c, mlp_spec()), InputError);
}

TEST(GaussianPolicy, BytesRoundTripAndForeignBlobs) {
  torch::manual_seed(3);
  PolicyConfig c;
  c.network = "conv";
  c.heads = "independent";
  GaussianPolicy a(c, conv_spec());
  a->update_normalizer(torch::rand({50, 20, 3}) * 4);
  {
    torch::NoGradGuard ng;
    a->log_std.fill_(-0.3);
    a->heads->mean_bias.add_(0.25);
  }
  const std::string bytes = policy_to_bytes(a);
  torch::manual_seed(99);
  GaussianPolicy b(c, conv_spec());
  policy_from_bytes(b, bytes, "ckpt.pt");
  const auto obs = torch::rand({3, 20, 3}) * 4;
  EXPECT_TRUE(torch::equal(a->mean_action(obs), b->mean_action(obs)));
  EXPECT_TRUE(torch::equal(a->dist(obs).log_std, b->dist(obs).log_std));
  EXPECT_EQ(b->obs_stats().count(), 50);

  EXPECT_THROW(policy_from_bytes(b, "not a policy", "ckpt.pt"), InputError);
  EXPECT_THROW(policy_from_bytes(b, bytes.substr(0, bytes.size() / 2), "ckpt.pt"), InputError);
  GaussianPolicy other(PolicyConfig{}, mlp_spec());
  try {
    policy_from_bytes(other, bytes, "ckpt.pt");
    FAIL() << "a conv policy's bytes loaded into an mlp policy";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ckpt.pt"), std::string::npos);
  }
}

TEST(PolicyConfig, ReadsDefaultsAndRejectsBadValues) {
  const auto c = PolicyConfig::read(Config::from_string("network: conv\nheads: mwr\nmwr_alpha: 3\n"));
  EXPECT_EQ(c.network, "conv");
  EXPECT_EQ(c.heads, "mwr");
  EXPECT_EQ(c.mwr_alpha, 3.0);
  EXPECT_EQ(c.hidden, (std::vector<int>{32, 32}));
  EXPECT_THROW(PolicyConfig::read(Config::from_string("heads: sometimes\n")), InputError);
  EXPECT_THROW(PolicyConfig::read(Config::from_string("kernels: [5, 4, 5]\n")), InputError);
  EXPECT_THROW(PolicyConfig::read(Config::from_string("channels: [8]\n")), InputError);
  EXPECT_THROW(PolicyConfig::read(Config::from_string("mwr_alpha: -1\n")), InputError);
}

namespace {
// An MLP policy with policy.squash: tanh on `obs` inputs and `act` actions in [lo, hi].
GaussianPolicy tanh_policy(int64_t obs, int64_t act, float lo, float hi) {
  PolicyConfig c;
  c.squash = "tanh";
  EnvSpec s;
  s.name = "toy";
  s.observation = Box::unbounded({obs});
  s.action = Box::uniform({act}, lo, hi);
  return GaussianPolicy(c, s);
}
}  // namespace

// policy.squash: tanh maps a draw u to offset + scale * tanh(u), inside the box at every u.
TEST(GaussianPolicy, TanhSquashMapsDrawsIntoTheBox) {
  GaussianPolicy pol = tanh_policy(4, 2, 180.f, 1900.f);
  const auto env = pol->to_env_action(torch::tensor({{0.f, 0.5f}, {40.f, -40.f}}));
  EXPECT_FLOAT_EQ(env[0][0].item<float>(), 1040.f);
  EXPECT_NEAR(env[0][1].item<float>(), 1040.f + 860.f * std::tanh(0.5f), 1e-3);
  EXPECT_FLOAT_EQ(env[1][0].item<float>(), 1900.f);
  EXPECT_FLOAT_EQ(env[1][1].item<float>(), 180.f);
}

// The squashed entropy estimate, averaged over many draws, against the entropy of
// a = tanh(u), u ~ N(mu, sigma), by quadrature of -int p(a) log p(a) da with
// p(a) = N(atanh a; mu, sigma) / (1 - a^2).
TEST(GaussianPolicy, TanhSquashEntropyMatchesQuadrature) {
  GaussianPolicy pol = tanh_policy(1, 1, -1.f, 1.f);
  const double pi = std::acos(-1.0);
  for (const auto [mu, sigma] : {std::pair{0.0, 1.0}, std::pair{1.5, 0.4}, std::pair{-0.7, 0.2}}) {
    // Quadrature in u (a = tanh u): H = -E_u[log N(u) - log(1 - tanh^2 u)].
    double h_ref = 0;
    const int n = 200000;
    const double lo = mu - 10 * sigma, du = 20 * sigma / n;
    for (int i = 0; i < n; ++i) {
      const double u = lo + (i + 0.5) * du;
      const double z = (u - mu) / sigma;
      const double logn = -0.5 * z * z - std::log(sigma) - 0.5 * std::log(2 * pi);
      const double t = std::tanh(u);
      h_ref -= std::exp(logn) * (logn - std::log(1 - t * t)) * du;
    }
    const int64_t draws = 1000000;
    torch::manual_seed(3);
    GaussianDist d{torch::full({draws, 1}, mu), torch::full({draws, 1}, std::log(sigma))};
    const torch::Tensor u = d.mean + sigma * torch::randn({draws, 1}, torch::kFloat64);
    const double h = pol->action_entropy(d, u).mean().item<double>();
    EXPECT_NEAR(h, h_ref, 5e-3) << "mu " << mu << " sigma " << sigma;
    // and below the Gaussian's: tanh contracts
    EXPECT_LT(h, GaussianPolicyImpl::entropy(d)[0].item<double>());
  }
}

// policy.bounded_mean: the mean is tanh of the output, inside (-1, 1) however large the weights,
// and starts at init_mean itself; init_mean outside (-1, 1) is an error naming the key.
TEST(GaussianPolicy, BoundedMeanStaysInsideTheBoxAndStartsAtInitMean) {
  PolicyConfig c;
  c.bounded_mean = true;
  c.init_mean = 0.8;
  c.last_layer_scale = 1e-6;
  EnvSpec s;
  s.name = "toy";
  s.observation = Box::unbounded({4});
  s.action = Box::uniform({3}, 180.f, 1900.f);
  torch::manual_seed(9);
  GaussianPolicy pol(c, s);
  const auto obs = torch::randn({16, 4});
  EXPECT_LT((pol->mean_action(obs) - 0.8).abs().max().item<double>(), 1e-4);
  {
    torch::NoGradGuard g;
    for (auto& p : pol->mlp->parameters()) p.mul_(1e6);  // outputs of +-1e5 and more
  }
  const auto mean = pol->mean_action(obs * 100);
  EXPECT_LE(mean.abs().max().item<float>(), 1.f);
  EXPECT_GT(mean.abs().max().item<float>(), 0.99f);
  const std::string msg = lwrl::testing::input_error_of([] {
    PolicyConfig::read(Config::from_string("bounded_mean: true\ninit_mean: 1.0\n", "p.yaml"));
  });
  EXPECT_NE(msg.find("init_mean"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(-1, 1)"), std::string::npos) << msg;
}
