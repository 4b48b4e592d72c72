// Baselines: the linear feature baseline reproduces a target that is exactly linear in its
// features (ridge regression with a tiny ridge), the value net lowers the squared error of a
// smooth target, and both round-trip through bytes.
#include <gtest/gtest.h>

#include "agents/policies/baseline.hpp"
#include "core/error.hpp"

using namespace lwrl;

namespace {
EnvSpec spec(std::vector<int64_t> obs_shape) {
  EnvSpec s;
  s.name = "toy";
  s.observation = Box::unbounded(obs_shape);
  s.action = Box::uniform({1}, -1.f, 1.f);
  return s;
}
}  // namespace

TEST(LinearFeatureBaseline, FeaturesFollowRllab) {
  const auto f = linear_baseline_features(torch::tensor({{12.f, -0.5f}}), torch::tensor({200.f}));
  // As in rllab, the square is of the clipped observation.
  const std::vector<double> expect{10, -0.5, 100, 0.25, 2, 4, 8, 1};
  ASSERT_EQ(f.size(1), 8);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(f[0][i].item<double>(), expect[i], 1e-9);
}

TEST(LinearFeatureBaseline, RecoversAnExactlyLinearTarget) {
  torch::manual_seed(0);
  auto b = make_baseline(BaselineConfig{}, spec({3}));
  const auto obs = torch::randn({400, 3});
  const auto t = torch::randint(0, 300, {400}).to(torch::kFloat32);
  const auto o = obs.to(torch::kFloat64);
  const auto al = t.to(torch::kFloat64) / 100;
  // y = 2 o0 - o1 + 0.5 o2^2 + 3 al - al^3 + 4
  const auto y = 2 * o.select(1, 0) - o.select(1, 1) + 0.5 * o.select(1, 2).pow(2) + 3 * al -
                 al.pow(3) + 4;
  EXPECT_TRUE(torch::allclose(b->predict(obs, t), torch::zeros({400})));  // unfitted: zero
  b->fit(obs, t, y.to(torch::kFloat32));
  const auto pred = b->predict(obs, t).to(torch::kFloat64);
  EXPECT_LT((pred - y).abs().max().item<double>(), 1e-3);

  auto c = make_baseline(BaselineConfig{}, spec({3}));
  c->from_bytes(b->to_bytes());
  EXPECT_TRUE(torch::allclose(c->predict(obs, t), b->predict(obs, t)));
  auto wrong = make_baseline(BaselineConfig{}, spec({5}));
  EXPECT_THROW(wrong->from_bytes(b->to_bytes()), InputError);
  EXPECT_THROW(wrong->from_bytes("garbage"), InputError);
}

TEST(ValueNetBaseline, FitLowersTheSquaredError) {
  torch::set_num_threads(1);
  torch::manual_seed(1);
  for (const std::string net : {"mlp", "conv"}) {
    BaselineConfig cfg;
    cfg.type = "value_net";
    cfg.network = net;
    cfg.channels = {4, 4};
    cfg.kernels = {3, 3};
    cfg.epochs = 30;
    cfg.learning_rate = 3e-3;
    auto b = make_baseline(cfg, spec({8, 2}));
    const auto obs = torch::randn({512, 8, 2});
    const auto t = torch::randint(0, 100, {512}).to(torch::kFloat32);
    const auto y = 5 * torch::tanh(obs.select(2, 0).sum(1) / 3) + 0.03 * t + 10;
    const double before = (b->predict(obs, t) - y).pow(2).mean().item<double>();
    b->fit(obs, t, y);
    const double after = (b->predict(obs, t) - y).pow(2).mean().item<double>();
    const double var = y.var().item<double>();
    EXPECT_LT(after, 0.2 * var) << net << ": mse " << after << " vs variance " << var;
    EXPECT_LT(after, before) << net;
    auto c = make_baseline(cfg, spec({8, 2}));
    c->from_bytes(b->to_bytes());
    EXPECT_TRUE(torch::allclose(c->predict(obs, t), b->predict(obs, t)));
  }
}

TEST(BaselineConfig, ReadsAndValidates) {
  const auto c = BaselineConfig::read(Config::from_string("type: value_net\nepochs: 3\n"));
  EXPECT_EQ(c.type, "value_net");
  EXPECT_EQ(c.epochs, 3);
  EXPECT_THROW(BaselineConfig::read(Config::from_string("type: gae\n")), InputError);
  EXPECT_THROW(BaselineConfig::read(Config::from_string("ridge: 0\n")), InputError);
  EXPECT_NE(make_baseline(BaselineConfig::read(Config::from_string("type: zero\n")), spec({2})),
            nullptr);
}
