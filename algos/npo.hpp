#pragma once
// Natural policy optimisation (rllab's NPO): minimise the surrogate subject to
// mean KL(pi_old || pi) <= step_size with the conjugate-gradient optimizer:
//   x = H^-1 g by CG on Fisher-vector products (double backprop of the mean KL, + damping),
//   step = sqrt(2 delta / x^T H x) x, then a backtracking line search that accepts only an
//   improving surrogate within the KL bound, else restores the old parameters.
// TRPO (Schulman et al. 2015) and TNPG (truncated natural gradient, one step of fixed KL
// length) are this algorithm with different settings (AlgoConfig).
// Parameters that the KL does not depend on (the MWR reference W_0) are outside the trust
// region: each update moves them to the minimiser of the penalty given the other parameters
// (for alpha/2 sum_j ||W_j - W_0||^2 that is W_0 = mean_j W_j, one gradient step of 1/(alpha n)).
#include "algos/algorithm.hpp"

namespace lwrl {

// H v = d/dtheta ((d/dtheta mean KL) . v) + P v + damping v, reusing the KL gradient graph.
// P is the Hessian of `penalty` (the MWR regulariser; none when undefined): the surrogate's
// penalty term is part of the objective, and a metric blind to its curvature lets CG take
// steps along the head weights that the penalty then undoes (the line search backtracked 9-10
// times per update on I-210 with MWR). With P >= 0, 1/2 s^T (F + P) s = delta still bounds the
// quadratic model of the KL. In distributed training obs are this rank's rows of `count`
// global ones and the products are summed over the ranks (the penalty is the same on every
// rank and is not summed).
class FisherVectorProduct {
 public:
  FisherVectorProduct(GaussianPolicy& policy, const torch::Tensor& obs,
                      const GaussianDist& old_dist, const std::vector<torch::Tensor>& params,
                      double damping, const Shard& shard = {}, int64_t count = 0,
                      const torch::Tensor& penalty = {});
  torch::Tensor operator()(const torch::Tensor& v) const;

 private:
  std::vector<torch::Tensor> params_;
  torch::Tensor grad_kl_, grad_penalty_;
  double damping_;
  Shard shard_;
};

class Npo : public Algorithm {
 public:
  explicit Npo(const AlgoConfig& cfg) : Algorithm(cfg) {}
  UpdateStats update(GaussianPolicy& policy, const UpdateData& data) override;
};

}  // namespace lwrl
