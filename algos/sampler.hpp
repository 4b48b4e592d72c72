#pragma once
// Collects a batch from a VecEnv with the current stochastic policy. Each batch starts fresh
// episodes from a seed derived from (seed, iteration), so an iteration depends only on the
// policy and that seed (a resumed run repeats an uninterrupted one); episodes cut by the end
// of the batch are treated as time-truncated and bootstrapped.
#include <torch/torch.h>

#include "agents/policies/gaussian_policy.hpp"
#include "algos/batch.hpp"
#include "core/vec_env.hpp"

namespace lwrl {

class Sampler {
 public:
  Sampler(VecEnv& venv, int steps_per_env) : venv_(venv), steps_per_env_(steps_per_env) {}
  int steps_per_env() const { return steps_per_env_; }
  Batch collect(GaussianPolicy& policy, at::Generator& gen, uint64_t episode_seed);

 private:
  VecEnv& venv_;
  int steps_per_env_;
};

}  // namespace lwrl
