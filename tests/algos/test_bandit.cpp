// Every algorithm, run through the real Trainer, moves the policy mean to within 0.1 of the
// known optimum of a one-step continuous bandit: reward -(a - a*)^2, a* = 0.7, a in [-2, 2].
#include <gtest/gtest.h>

#include <filesystem>

#include "experiments/trainer.hpp"

using namespace lwrl;

namespace {
constexpr double kOptimum = 0.7;

class Bandit : public Env {
 public:
  Bandit() {
    spec_.name = "bandit";
    spec_.observation = Box::uniform({1}, 0.f, 1.f);
    spec_.action = Box::uniform({1}, -2.f, 2.f);
    spec_.horizon = 1;
  }
  const EnvSpec& spec() const override { return spec_; }
  void reset(uint64_t, span<float> obs) override { obs[0] = 0.5f; }
  StepResult step(span<const float> a, span<float> obs) override {
    const double x = std::clamp<double>(a[0], -2.0, 2.0);
    obs[0] = 0.5f;
    StepResult r;
    r.reward = -(x - kOptimum) * (x - kOptimum);
    r.truncated = true;
    return r;
  }

 private:
  EnvSpec spec_;
};

double train_bandit(const std::string& algo, int iterations) {
  Experiment exp;
  exp.name = "bandit_" + algo;
  exp.seed = 1;
  exp.env_factory = [] { return std::make_unique<Bandit>(); };
  exp.policy.hidden = {8};
  exp.policy.normalize_obs = false;
  exp.baseline.type = "zero";
  AlgoConfig a;
  a.name = algo;
  a.step_size = 0.05;
  a.learning_rate = algo == "vpg" ? 0.05 : 0.01;
  a.minibatches = 4;
  exp.algo = a;
  exp.train.iterations = iterations;
  exp.train.batch_size = 256;
  exp.train.num_envs = 2;
  exp.train.env_threads = 1;
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("lwrl_bandit_" + algo)).string();
  std::filesystem::remove_all(dir);
  Trainer t(exp, make_run_dir(dir, exp.name, exp.seed), false);
  t.run();
  torch::NoGradGuard g;
  const double mean =
      t.policy()->to_env_action(t.policy()->mean_action(torch::full({1, 1}, 0.5f))).item<double>();
  std::filesystem::remove_all(dir);
  return mean;
}
}  // namespace

class BanditTest : public ::testing::TestWithParam<std::pair<std::string, int>> {};

TEST_P(BanditTest, MovesTheMeanToTheOptimum) {
  const auto [algo, iterations] = GetParam();
  const double mean = train_bandit(algo, iterations);
  EXPECT_NEAR(mean, kOptimum, 0.1) << algo;
}

INSTANTIATE_TEST_SUITE_P(
    AllAlgorithms, BanditTest,
    ::testing::Values(std::make_pair(std::string("vpg"), 40), std::make_pair(std::string("tnpg"), 40),
                      std::make_pair(std::string("trpo"), 40),
                      std::make_pair(std::string("ppo_clip"), 30),
                      std::make_pair(std::string("ppo_penalty"), 40)),
    [](const auto& info) { return info.param.first; });
