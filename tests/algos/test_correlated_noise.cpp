// The Sampler's time-correlated action noise (algo.noise_correlation): each step's action is
// still N(mean, sigma^2) (variance 1 of z = (a - mean) / sigma), successive draws of an episode
// correlate with rho (the AR(1) recursion), the noise restarts with each episode, and the first
// step is the independent sampler's draw.
#include <gtest/gtest.h>

#include <cmath>

#include "algos/algo_config.hpp"
#include "algos/sampler.hpp"
#include "core/vec_env.hpp"
#include "envs/pendulum/pendulum.hpp"

using namespace lwrl;

namespace {
constexpr int kEnvs = 8, kSteps = 400;  // two pendulum episodes (horizon 200) per env

struct Draws {
  torch::Tensor z;  // [T, N]: (a - mean) / sigma
  torch::Tensor a;  // [T * N, 1]
};

Draws draws(double rho) {
  torch::set_num_threads(1);
  torch::manual_seed(0);
  VecEnv venv([] { return std::make_unique<Pendulum>(PendulumConfig{}); }, kEnvs, 1);
  PolicyConfig cfg;
  cfg.hidden = {8};
  GaussianPolicy policy(cfg, venv.spec());
  Sampler sampler(venv, kSteps, 0, 0, rho);
  auto gen = at::detail::createCPUGenerator(5);
  const Batch b = sampler.collect(policy, gen, 9);
  const torch::Tensor z = (b.actions - b.means) * torch::exp(-b.log_stds);
  return {z.view({kSteps, kEnvs}), b.actions};
}

// Lag-1 correlation of z over the steps t -> t + 1 inside an episode.
double lag1(const torch::Tensor& z) {
  const torch::Tensor x = torch::cat({z.narrow(0, 0, 199), z.narrow(0, 200, 199)});
  const torch::Tensor y = torch::cat({z.narrow(0, 1, 199), z.narrow(0, 201, 199)});
  const torch::Tensor xc = x - x.mean(), yc = y - y.mean();
  return ((xc * yc).mean() / (xc.pow(2).mean() * yc.pow(2).mean()).sqrt()).item<double>();
}
}  // namespace

TEST(CorrelatedNoise, ArOneWithTheGaussianMarginal) {
  // 3200 draws: the lag-1 estimate has sd about sqrt((1 - rho^2) / n) (0.008 at 0.9, 0.018 at
  // 0); the variance's sd about sqrt(2 (1 + rho^2) / ((1 - rho^2) n)) (0.08 at 0.9).
  const Draws white = draws(0.0), red = draws(0.9);
  EXPECT_NEAR(lag1(white.z), 0.0, 0.08);
  EXPECT_NEAR(lag1(red.z), 0.9, 0.04);
  EXPECT_NEAR(white.z.var().item<double>(), 1.0, 0.12);
  EXPECT_NEAR(red.z.var().item<double>(), 1.0, 0.3);
  // Step 0 draws xi_0 in both: the same actions.
  EXPECT_TRUE(torch::allclose(white.a.narrow(0, 0, kEnvs), red.a.narrow(0, 0, kEnvs)));
  EXPECT_FALSE(torch::allclose(white.a.narrow(0, kEnvs, kEnvs), red.a.narrow(0, kEnvs, kEnvs)));
}

TEST(CorrelatedNoise, RestartsWithEachEpisode) {
  // rho = 0.999: inside an episode a step changes z by N(0, 2 (1 - rho)), sd 0.045; at the
  // episode boundary z is a fresh draw, |xi - z| about 1.1 on average.
  const torch::Tensor z = draws(0.999).z;
  const torch::Tensor step = (z.narrow(0, 1, kSteps - 1) - z.narrow(0, 0, kSteps - 1)).abs();
  const torch::Tensor inside = torch::cat({step.narrow(0, 0, 199), step.narrow(0, 200, 199)});
  EXPECT_LT(inside.max().item<double>(), 0.3);
  EXPECT_GT(step[199].mean().item<double>(), 0.4);  // z[200] - z[199]: the second episode's start
}

TEST(CorrelatedNoise, CorrelationMustBeBelowOne) {
  const Config c = Config::from_string("algo:\n  name: ppo_clip\n  noise_correlation: 1\n", "exp.yaml");
  try {
    AlgoConfig::read(c.section("algo"));
    FAIL() << "noise_correlation 1 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("noise_correlation"), std::string::npos) << e.what();
  }
  EXPECT_EQ(AlgoConfig::read(Config::from_string("algo:\n  name: ppo_clip\n", "e.yaml").section("algo"))
                .noise_correlation, 0.0);
}
