#pragma once
// Small policies and batches for the algorithm tests.
#include "core/torch/torch_api.hpp"

#include "agents/policies/gaussian_policy.hpp"
#include "algos/algorithm.hpp"

namespace lwrl::testing {

inline EnvSpec tiny_spec(int obs = 2, int act = 1) {
  EnvSpec s;
  s.name = "tiny";
  s.observation = Box::unbounded({obs});
  s.action = Box::uniform({act}, -1.f, 1.f);
  s.horizon = 1;
  return s;
}

inline GaussianPolicy tiny_policy(const EnvSpec& spec, std::vector<int> hidden = {4}) {
  torch::manual_seed(0);
  PolicyConfig cfg;
  cfg.hidden = std::move(hidden);
  cfg.normalize_obs = false;
  cfg.last_layer_scale = 1.0;
  return GaussianPolicy(cfg, spec);
}

// A batch with actions drawn from the policy and advantages that favour a > 0.
inline UpdateData tiny_batch(GaussianPolicy& policy, int n = 256) {
  torch::manual_seed(1);
  UpdateData d;
  const int64_t obs_dim = policy->spec().observation.shape[0];
  d.obs = torch::randn({n, obs_dim});
  auto gen = at::detail::createCPUGenerator(5);
  torch::NoGradGuard g;
  const GaussianDist dist = policy->dist(d.obs);
  d.old_dist = {dist.mean.detach(), dist.log_std.detach()};
  d.actions = policy->sample(d.old_dist, gen);
  d.old_log_probs = GaussianPolicyImpl::log_prob(d.old_dist, d.actions);
  const torch::Tensor adv = d.actions.sum(1);
  d.advantages = (adv - adv.mean()) / (adv.std() + 1e-8);
  return d;
}

}  // namespace lwrl::testing
