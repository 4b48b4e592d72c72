#pragma once
// The policy update of one iteration, common to VPG, NPO (TRPO, TNPG) and PPO. Every objective
// includes the policy's regulariser (the MWR penalty, paper section "Mutual Weight
// Regularization") and the optional entropy bonus.
#include "core/torch/torch_api.hpp"

#include <map>
#include <memory>
#include <string>

#include "agents/policies/gaussian_policy.hpp"
#include "algos/algo_config.hpp"
#include "algos/batch.hpp"
#include "core/torch/shard.hpp"

namespace lwrl {

// What an update sees: the batch's (raw) observations, the sampled actions, the advantages
// and pi_old, the policy that acted: its distribution and log-probabilities as recorded at
// sampling. In distributed training they are this rank's rows of the batch (`shard`); every
// mean is over the whole batch. `seed` (from the run seed and the iteration) seeds whatever
// the update draws, e.g. PPO's minibatch shuffles.
struct UpdateData {
  torch::Tensor obs, actions, advantages;
  GaussianDist old_dist;
  torch::Tensor old_log_probs;
  Shard shard;  // a single process by default
  uint64_t seed = 0;
};

// The update's view of a sampled batch (advantages left to the caller).
UpdateData update_data(const Batch& batch, const Shard& shard, uint64_t seed);

using UpdateStats = std::map<std::string, double>;

class Algorithm {
 public:
  explicit Algorithm(const AlgoConfig& cfg) : cfg_(cfg) {}
  virtual ~Algorithm() = default;
  const AlgoConfig& config() const { return cfg_; }
  // Changes the policy's parameters; returns progress columns (LossBefore, LossAfter, MeanKL,
  // dLoss and algorithm-specific ones).
  virtual UpdateStats update(GaussianPolicy& policy, const UpdateData& data) = 0;
  // Optimiser state (Adam moments, PPO's penalty) for checkpoints.
  virtual std::string state_to_bytes() { return {}; }
  virtual void state_from_bytes(const std::string& bytes) {}

 protected:
  AlgoConfig cfg_;
};

// The importance-sampled surrogate loss  L = -mean(ratio A) + regulariser + distribution terms
// (Schulman et al. 2015, eq. 14; docs/algorithms.md); ratio = exp(log pi(a|s) - log pi_old(a|s)).
// In distributed training both return this rank's share (Shard::mean): data.shard.total of
// the value is the batch's.
torch::Tensor surrogate_loss(GaussianPolicy& policy, const GaussianDist& dist,
                             const UpdateData& data, const AlgoConfig& cfg);
// The terms of every objective that depend on the distribution alone, averaged over `count`
// global rows (this rank's share):
//   - c_H mean(H)                                entropy bonus (entropy_coef)
//   + c_B mean(mean_j max(0, |mu_j| - b)^2)      mean-bound penalty (mean_bound_coef, mean_bound)
// The penalty keeps a mean near the box [-1, 1] where the draws are clipped: beyond it every
// draw applies the same action and carries no gradient (rl_games' "bounds loss").
torch::Tensor distribution_terms(const GaussianDist& dist, const AlgoConfig& cfg,
                                 const Shard& shard, int64_t count);
// Per row: mean_j max(0, |mu_j| - bound)^2, over the acting elements when `mask` is given.
torch::Tensor mean_bound_penalty(const torch::Tensor& mean, double bound,
                                 const torch::Tensor& mask = {});
// Mean KL(pi_old || pi) over the batch.
torch::Tensor mean_kl(const GaussianDist& old_dist, const GaussianDist& dist,
                      const Shard& shard = {});

std::unique_ptr<Algorithm> make_algorithm(const AlgoConfig& cfg, GaussianPolicy& policy);

// Helpers for optimiser state in checkpoints.
std::string optimizer_to_bytes(torch::optim::Optimizer& opt);
void optimizer_from_bytes(torch::optim::Optimizer& opt, const std::string& bytes);

}  // namespace lwrl
