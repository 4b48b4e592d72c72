// AlgoConfig::read, the real reader: the documented defaults per algorithm, only the chosen
// algorithm's keys in the resolved configuration, and a key of another algorithm rejected with
// file, line and key.
#include <gtest/gtest.h>

#include "algos/algo_config.hpp"

using namespace lwrl;

namespace {
AlgoConfig read(const std::string& yaml) {
  const Config c = Config::from_string(yaml, "exp.yaml");
  return AlgoConfig::read(c.section("algo"));
}
std::string error_of(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(AlgoConfig, DefaultsOfEachAlgorithm) {
  const AlgoConfig trpo = read("algo:\n  name: trpo\n");
  EXPECT_EQ(trpo.step_size, 0.01);
  EXPECT_EQ(trpo.max_backtracks, 15);
  EXPECT_FALSE(trpo.accept_violation);
  EXPECT_EQ(trpo.gae_lambda, 0.97);
  EXPECT_EQ(trpo.discount, 0.99);
  const AlgoConfig tnpg = read("algo:\n  name: tnpg\n");
  EXPECT_EQ(tnpg.max_backtracks, 1);     // garage's TNPG: one natural step...
  EXPECT_FALSE(tnpg.accept_violation);   // ... rejected when it fails the line-search test
  const AlgoConfig ppo = read("algo:\n  name: ppo_clip\n");
  EXPECT_EQ(ppo.learning_rate, 3e-4);
  EXPECT_EQ(ppo.gae_lambda, 0.95);
  EXPECT_EQ(ppo.epochs, 10);
  EXPECT_EQ(ppo.minibatches, 32);
  EXPECT_EQ(ppo.clip_range, 0.2);
  EXPECT_EQ(ppo.max_grad_norm, 0.5);
  const AlgoConfig vpg = read("algo:\n  name: vpg\n");
  EXPECT_EQ(vpg.learning_rate, 1e-3);
  const AlgoConfig pen = read("algo:\n  name: ppo_penalty\n");
  EXPECT_EQ(pen.initial_penalty, 1.0);
  EXPECT_EQ(pen.max_penalty_itr, 10);
  EXPECT_EQ(read("algo: {}\n").name, "trpo");
}

TEST(AlgoConfig, OverridesAreRead) {
  const AlgoConfig a = read("algo:\n  name: ppo_clip\n  epochs: 3\n  learning_rate: 0.01\n");
  EXPECT_EQ(a.epochs, 3);
  EXPECT_EQ(a.learning_rate, 0.01);
}

TEST(AlgoConfig, AKeyOfAnotherAlgorithmIsAnError) {
  const std::string e = error_of("algo:\n  name: trpo\n  epochs: 4\n");
  EXPECT_NE(e.find("exp.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("algo.epochs"), std::string::npos) << e;
  EXPECT_NE(e.find("ppo_clip"), std::string::npos) << e;
  EXPECT_NE(error_of("algo:\n  name: ppo_clip\n  cg_iters: 4\n").find("algo.cg_iters"),
            std::string::npos);
  EXPECT_NE(error_of("algo:\n  name: vpg\n  step_size: 0.1\n").find("algo.step_size"),
            std::string::npos);
  // A key both algorithms use is fine.
  EXPECT_EQ(error_of("algo:\n  name: ppo_penalty\n  step_size: 0.1\n"), "");
}

TEST(AlgoConfig, ResolvedConfigurationListsOnlyTheChosenAlgorithmsKeys) {
  const Config c = Config::from_string("algo:\n  name: trpo\n", "exp.yaml");
  AlgoConfig::read(c.section("algo"));
  const YAML::Node algo = c.resolved()["algo"];
  EXPECT_TRUE(algo["step_size"]);
  EXPECT_TRUE(algo["cg_iters"]);
  EXPECT_FALSE(algo["epochs"]);
  EXPECT_FALSE(algo["learning_rate"]);
  EXPECT_FALSE(algo["initial_penalty"]);
}

TEST(AlgoConfig, SwitchingTheAlgorithmWithSetIgnoresTheOthersKeys) {
  const Config c = Config::from_string("algo:\n  name: ppo_clip\n  epochs: 4\n", "exp.yaml",
                                       {"algo.name=trpo"});
  const AlgoConfig a = AlgoConfig::read(c.section("algo"));
  EXPECT_EQ(a.name, "trpo");
  EXPECT_NO_THROW(c.finish());
  EXPECT_FALSE(c.resolved()["algo"]["epochs"]);
}
