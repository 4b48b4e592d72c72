// The data flow of one training iteration: the update is measured against the policy that
// acted (its KL bound holds between the sampling policy and the updated one, both with the
// normaliser statistics used while sampling), and the normaliser takes the batch only after.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/csv.hpp"
#include "experiments/trainer.hpp"

using namespace lwrl;
namespace fs = std::filesystem;

TEST(TrainerDataFlow, TheUpdateIsMeasuredAgainstThePolicyThatActed) {
  torch::set_num_threads(1);
  const Experiment exp = Experiment::load(
      std::string(LWRL_SOURCE_DIR) + "/experiments/pendulum/trpo.yaml",
      {"train.iterations=1", "train.batch_size=400", "train.num_envs=2", "train.env_threads=1",
       "policy.normalize_obs=true", "train.eval_every=0"});
  const auto dir = fs::temp_directory_path() / ("lwrl_order_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const RunDir run = make_run_dir(dir.string(), exp.name, exp.seed);
  Trainer t(exp, run, false);
  const std::string acted = policy_to_bytes(t.policy());  // the policy that will sample
  ASSERT_TRUE(t.run());
  const Batch& b = t.last_batch();
  // The normaliser has taken the batch...
  EXPECT_EQ(t.policy()->obs_stats().count(), static_cast<double>(b.env_steps()));
  // ... after the update: the step, seen with the statistics the sampling policy used, has the
  // KL that TRPO reported and kept within its bound.
  GaussianPolicy before(exp.policy, t.spec()), after(exp.policy, t.spec());
  policy_from_bytes(before, acted, "before");
  policy_from_bytes(after, policy_to_bytes(t.policy()), "after");
  after->set_obs_stats(before->obs_stats());
  torch::NoGradGuard g;
  const double kl =
      GaussianPolicyImpl::kl(before->dist(b.obs), after->dist(b.obs)).mean().item<double>();
  const double reported = read_csv(run.progress()).column_values("MeanKL").at(0);
  EXPECT_GT(kl, 0.0);
  EXPECT_LE(kl, exp.algo.step_size * (1 + 1e-4));
  EXPECT_NEAR(kl, reported, 1e-6 + 1e-4 * reported);
  fs::remove_all(dir);
}
