#pragma once
// PPO with an adaptive KL penalty, as rllab's "PPO" (PenaltyLbfgsOptimizer):
//   minimise  L_surr + beta mean KL(pi_old || pi)  by L-BFGS (lbfgs_iters iterations),
// retrying from the old parameters with beta x2 while KL > step_size (at most max_penalty_itr
// tries), and halving beta for the next iteration when KL < step_size / 2; beta stays in
// [min_penalty, max_penalty].
#include "algos/algorithm.hpp"

namespace lwrl {

class PpoPenalty : public Algorithm {
 public:
  explicit PpoPenalty(const AlgoConfig& cfg) : Algorithm(cfg), beta_(cfg.initial_penalty) {}
  UpdateStats update(GaussianPolicy& policy, const UpdateData& data) override;
  std::string state_to_bytes() override { return std::to_string(beta_); }
  void state_from_bytes(const std::string& b) override { if (!b.empty()) beta_ = std::stod(b); }
  double penalty() const { return beta_; }

 private:
  double beta_;
};

}  // namespace lwrl
