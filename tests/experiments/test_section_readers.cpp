// The project's section readers on the real experiment files: the keys a file leaves out take
// the documented defaults (the values of the paper's settings and of the libraries the
// defaults follow), the keys it gives are read, and the resolved configuration written to a
// run directory holds every default and loads to the same settings. (The algo section's
// reader is tested with the algorithms.)
#include <gtest/gtest.h>

#include <cmath>

#include <fstream>

#include "envs/bay_bridge/bay_bridge.hpp"
#include "envs/freeway/freeway.hpp"
#include "experiments/experiment.hpp"
#include "tests/support/test_support.hpp"

using namespace lwrl;

namespace {
Experiment load(const std::string& file, const std::vector<std::string>& sets = {}) {
  return Experiment::load(std::string(LWRL_SOURCE_DIR) + "/experiments/" + file, sets);
}
}  // namespace

TEST(SectionReaders, PolicyBaselineTrainAndEvalDefaultsOnTheBayBridgeFile) {
  // bay_bridge/ppo_clip.yaml gives policy.{network, hidden, activation}, baseline.type,
  // train.{iterations, batch_size, num_envs, env_threads} and eval.episodes only.
  const Experiment x = load("bay_bridge/ppo_clip.yaml");
  EXPECT_EQ(x.env_type, "bay_bridge");
  EXPECT_EQ(x.seed, 0u);
  EXPECT_EQ(x.policy.network, "mlp");
  EXPECT_EQ(x.policy.hidden, (std::vector<int>{32, 32}));
  EXPECT_EQ(x.policy.activation, "tanh");
  EXPECT_EQ(x.policy.init_log_std, 0.0);  // std 1, rllab / garage
  EXPECT_EQ(x.policy.min_log_std, -5.0);
  EXPECT_TRUE(x.policy.normalize_obs);
  EXPECT_EQ(x.policy.last_layer_scale, 0.01);
  EXPECT_EQ(x.policy.init_mean, 0.0);
  EXPECT_EQ(x.baseline.type, "linear");
  EXPECT_EQ(x.baseline.ridge, 1e-5);  // rllab's LinearFeatureBaseline reg_coeff
  EXPECT_EQ(x.train.iterations, 100);
  EXPECT_EQ(x.train.batch_size, 4800);
  EXPECT_EQ(x.train.num_envs, 4);
  EXPECT_EQ(x.train.env_threads, 2);
  EXPECT_EQ(x.train.torch_threads, 1);
  EXPECT_EQ(x.train.checkpoint_every, 1);
  EXPECT_EQ(x.train.eval_every, 5);
  EXPECT_TRUE(x.train.log_timings);
  EXPECT_EQ(x.eval.episodes, 10);
  EXPECT_EQ(x.eval.seed, 1000000u);
  EXPECT_TRUE(x.eval.controllers.empty());  // the expert controllers are the freeway's
  // The env section: accidents on (the file), the paper's bridge otherwise.
  const BayBridgeConfig b = BayBridgeConfig::read(x.root.section("env"));
  EXPECT_TRUE(b.accidents.enabled);
  EXPECT_EQ(b.length_mi, 5);
  EXPECT_EQ(b.cells, 20);
  EXPECT_EQ(b.road.vf_mph, 60);
  EXPECT_EQ(b.road.rho_jam_veh_per_mi, 1000);
  EXPECT_EQ(b.road.capacity_vph, 10000);
  EXPECT_EQ(b.horizon * b.decision_dt_s, 2400);  // 40 min
}

TEST(SectionReaders, ConvPolicyValueBaselineAndNoisyEvaluationOnTheI210File) {
  const Experiment x = load("i210e/mwr.yaml");
  EXPECT_EQ(x.policy.network, "conv");
  EXPECT_EQ(x.policy.channels, (std::vector<int>{16, 16, 8}));
  EXPECT_EQ(x.policy.kernels, (std::vector<int>{5, 5, 5}));
  EXPECT_EQ(x.policy.heads, "mwr");
  EXPECT_EQ(x.policy.init_mean, 0.5);
  EXPECT_EQ(x.policy.init_log_std, -1.0);
  EXPECT_FALSE(x.policy.per_ramp_log_std);
  EXPECT_EQ(x.baseline.type, "value_net");
  EXPECT_EQ(x.baseline.hidden, (std::vector<int>{64, 64}));
  EXPECT_EQ(x.baseline.epochs, 10);
  EXPECT_EQ(x.baseline.learning_rate, 1e-3);
  EXPECT_EQ(x.baseline.minibatch_size, 256);
  EXPECT_EQ(x.eval.controllers, (std::vector<std::string>{"norm", "alinea"}));
  // Training on the deterministic day, evaluating on noisy days (eval.env_set).
  const auto train_env = x.env_factory(), eval_env = x.eval_env_factory();
  const auto* train_fw = dynamic_cast<const Freeway*>(train_env.get());
  const auto* eval_fw = dynamic_cast<const Freeway*>(eval_env.get());
  ASSERT_TRUE(train_fw && eval_fw);
  EXPECT_EQ(train_fw->config().demand_noise, 0.0);
  EXPECT_EQ(eval_fw->config().demand_noise, 0.02);
  for (const Freeway* f : {train_fw, eval_fw}) {
    EXPECT_EQ(f->config().reward, "outflow_minus_vht");
    EXPECT_EQ(f->config().decision_dt_s, 32);
    EXPECT_EQ(f->config().duration_s, 4 * 3600);
    EXPECT_EQ(f->config().start_s, 12 * 3600);
    EXPECT_TRUE(std::isnan(f->config().warmup_s));  // default: follow the scenario ...
    EXPECT_EQ(f->warmup_s(), 1800);                  // ... and i210e gives no day start
    EXPECT_EQ(f->config().reward_scale, 100);
    EXPECT_EQ(f->config().vht_weight, 1);
  }
}

TEST(SectionReaders, OverridesReachTheReaders) {
  const Experiment x =
      load("pendulum/trpo.yaml", {"policy.hidden=[8]", "baseline.epochs=2", "train.num_envs=2",
                                  "eval.episodes=3", "env.max_torque=1.5"});
  EXPECT_EQ(x.policy.hidden, (std::vector<int>{8}));
  EXPECT_EQ(x.baseline.epochs, 2);
  EXPECT_EQ(x.train.num_envs, 2);
  EXPECT_EQ(x.eval.episodes, 3);
  EXPECT_FLOAT_EQ(x.env_factory()->spec().action.high[0], 1.5f);
}

TEST(SectionReaders, TheResolvedConfigurationHoldsEveryDefaultAndReloadsToTheSameSettings) {
  const Experiment x = load("bay_bridge/ppo_clip.yaml");
  const std::string text = x.resolved_yaml();
  for (const char* key : {"init_log_std:", "min_log_std:", "normalize_obs:", "ridge:",
                          "torch_threads:", "checkpoint_every:", "eval_every:", "log_timings:",
                          "seed:", "length_mi:", "arrival_mean_vph:", "target_shape:"})
    EXPECT_NE(text.find(key), std::string::npos) << key << " missing from\n" << text;
  const lwrl::testing::ScratchDir scratch("section_readers");
  std::ofstream(scratch.file("config.yaml")) << text;
  const Experiment y = Experiment::load(scratch.file("config.yaml"));
  EXPECT_EQ(y.resolved_yaml(), text);
  EXPECT_EQ(y.policy.hidden, x.policy.hidden);
  EXPECT_EQ(y.train.eval_every, x.train.eval_every);
}
