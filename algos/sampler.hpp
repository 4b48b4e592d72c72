#pragma once
// Collects a batch from a VecEnv with the current stochastic policy. Each batch starts fresh
// episodes from a seed derived from (seed, iteration), so an iteration depends only on the
// policy and that seed (a resumed run repeats an uninterrupted one); episodes cut by the end
// of the batch are treated as time-truncated and bootstrapped. With a noise correlation rho
// (algo.noise_correlation), each env's action noise is AR(1) in time and restarts with every
// episode: eps_t = rho eps_{t-1} + sqrt(1 - rho^2) xi_t.
#include "core/torch/torch_api.hpp"

#include "agents/policies/gaussian_policy.hpp"
#include "algos/batch.hpp"
#include "core/vec_env.hpp"

namespace lwrl {

// In distributed training the VecEnv holds env slots [first_slot, first_slot + n) of
// total_slots and the action noise is those rows of one draw for all slots: the ranks' batches
// together are the batch of one process stepping every slot.
class Sampler {
 public:
  Sampler(VecEnv& venv, int steps_per_env, int first_slot = 0, int total_slots = 0,
          double noise_correlation = 0)
      : venv_(venv), steps_per_env_(steps_per_env), first_slot_(first_slot),
        total_slots_(total_slots > 0 ? total_slots : venv.num_envs()),
        rho_(noise_correlation) {}
  int steps_per_env() const { return steps_per_env_; }
  Batch collect(GaussianPolicy& policy, at::Generator& gen, uint64_t episode_seed);

 private:
  VecEnv& venv_;
  int steps_per_env_;
  int first_slot_, total_slots_;
  double rho_;
};

}  // namespace lwrl
