#pragma once
// PPO with the clipped surrogate (Schulman et al. 2017, eq. 7):
//   L = -mean(min(r A, clip(r, 1-eps, 1+eps) A)) + regulariser,  r = pi / pi_old,
// minimised by Adam over `epochs` passes of `minibatches` shuffled minibatches, with
// per-minibatch advantage normalisation, gradient-norm clipping and optional KL early stop.
// The shuffles are drawn from UpdateData::seed. With algo.ratio: per_action each action element
// j (a ramp, one agent of the paper's multi-agent view) has its own ratio r_j and the objective
// is mean_j min(r_j A, clip(r_j) A), as in multi-agent PPO (MAPPO, Yu et al. 2022): one clip on
// the joint ratio of A elements lets each element's mean move only ~1/sqrt(A) as far.
// Distributed: every rank draws the same permutation of the global batch; a minibatch is a set
// of global rows, each rank takes the ones it holds and the gradients are summed over ranks.
#include "algos/algorithm.hpp"

namespace lwrl {

// min(r A, clip(r, 1-eps, 1+eps) A) per row.
torch::Tensor ppo_clip_objective(const torch::Tensor& log_probs, const torch::Tensor& old_log_probs,
                                 const torch::Tensor& advantages, double clip_range);
// The clipped loss of one minibatch: -mean(ppo_clip_objective).
torch::Tensor ppo_clip_loss(const torch::Tensor& log_probs, const torch::Tensor& old_log_probs,
                            const torch::Tensor& advantages, double clip_range);

class PpoClip : public Algorithm {
 public:
  PpoClip(const AlgoConfig& cfg, GaussianPolicy& policy);
  UpdateStats update(GaussianPolicy& policy, const UpdateData& data) override;
  std::string state_to_bytes() override;
  void state_from_bytes(const std::string& b) override;

 private:
  torch::optim::Adam adam_;
};

}  // namespace lwrl
