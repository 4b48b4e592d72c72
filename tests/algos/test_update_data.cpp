// The update's pi_old is the policy that acted: the distribution and log-probabilities the
// Sampler recorded, not a re-evaluation of the policy after its normaliser moved.
#include <gtest/gtest.h>

#include "algos/algorithm.hpp"
#include "algos/sampler.hpp"
#include "core/vec_env.hpp"
#include "envs/pendulum/pendulum.hpp"

using namespace lwrl;

TEST(UpdateData, OldPolicyIsTheOneThatSampled) {
  torch::set_num_threads(1);
  torch::manual_seed(0);
  VecEnv venv([] { return std::make_unique<Pendulum>(PendulumConfig{}); }, 2, 1);
  PolicyConfig cfg;
  cfg.hidden = {8};
  GaussianPolicy policy(cfg, venv.spec());  // normalize_obs: the default
  Sampler sampler(venv, 16);
  auto gen = at::detail::createCPUGenerator(3);
  const Batch b = sampler.collect(policy, gen, 7);
  {
    torch::NoGradGuard g;  // what the policy gave while it acted
    const GaussianDist d = policy->dist(b.obs);
    ASSERT_LT((d.mean - b.means).abs().max().item<double>(), 1e-5);
    ASSERT_LT((d.log_std - b.log_stds).abs().max().item<double>(), 1e-6);
    ASSERT_LT((GaussianPolicyImpl::log_prob(d, b.actions) - b.log_probs).abs().max().item<double>(),
              1e-4);
  }
  policy->update_normalizer(b.obs);  // the policy changes after sampling
  const UpdateData data = update_data(b, Shard::whole(b.env_steps()), 11);
  torch::NoGradGuard g;
  const GaussianDist moved = policy->dist(b.obs);
  EXPECT_GT((moved.mean - b.means).abs().max().item<double>(), 1e-3);  // the change is real
  EXPECT_TRUE(torch::equal(data.old_dist.mean, b.means));
  EXPECT_TRUE(torch::equal(data.old_dist.log_std, b.log_stds));
  EXPECT_TRUE(torch::equal(data.old_log_probs, b.log_probs));
  EXPECT_TRUE(torch::equal(data.obs, b.obs));
  EXPECT_TRUE(torch::equal(data.actions, b.actions));
  EXPECT_EQ(data.seed, 11u);
}
