#include "algos/ppo_penalty.hpp"

#include <algorithm>
#include <cmath>

#include "algos/flat_params.hpp"

namespace lwrl {

UpdateStats PpoPenalty::update(GaussianPolicy& policy, const UpdateData& data) {
  const auto params = policy->trainable_parameters();
  const torch::Tensor theta0 = get_flat_params(params);
  const Shard& s = data.shard;  // distributed: losses and gradients summed over the ranks
  double loss_before;
  {
    torch::NoGradGuard g;
    loss_before = s.total(surrogate_loss(policy, policy->dist(data.obs), data, cfg_)
                              .item<double>());
  }
  double loss_after = loss_before, kl = 0.0;
  int tries = 0;  // L-BFGS runs made
  bool kept = false;
  while (tries < cfg_.max_penalty_itr) {
    ++tries;
    set_flat_params(params, theta0);
    torch::optim::LBFGS lbfgs(params, torch::optim::LBFGSOptions(1.0).max_iter(cfg_.lbfgs_iters));
    const double beta = beta_;
    auto closure = [&]() -> torch::Tensor {
      lbfgs.zero_grad();
      const GaussianDist d = policy->dist(data.obs);
      torch::Tensor loss = surrogate_loss(policy, d, data, cfg_) +
                           beta * mean_kl(data.old_dist, d, s);
      loss.backward();
      if (!s.distributed()) return loss;
      s.sum_gradients(params);
      return torch::tensor(s.total(loss.item<double>()), loss.options());
    };
    lbfgs.step(closure);
    {
      torch::NoGradGuard g;
      const GaussianDist d = policy->dist(data.obs);
      loss_after = s.total(surrogate_loss(policy, d, data, cfg_).item<double>());
      kl = s.total(mean_kl(data.old_dist, d, s).item<double>());
    }
    kept = std::isfinite(loss_after) && std::isfinite(kl) && kl <= cfg_.step_size;
    // Double beta only for another try: the reported penalty is the one the last try used.
    if (kept || beta_ >= cfg_.max_penalty || tries == cfg_.max_penalty_itr) break;
    beta_ = std::min(beta_ * 2.0, cfg_.max_penalty);
  }
  const double used_beta = beta_;
  if (!kept) {
    // No penalty kept the step inside the bound: keep the old parameters, and beta (too small
    // for this batch) is not lowered.
    set_flat_params(params, theta0);
    loss_after = loss_before;
    kl = 0.0;
  } else if (kl < cfg_.step_size / 2) {
    beta_ = std::max(beta_ / 2.0, cfg_.min_penalty);
  }
  return {{"LossBefore", loss_before}, {"LossAfter", loss_after},
          {"dLoss", loss_before - loss_after}, {"MeanKL", kl},
          {"Penalty", used_beta}, {"PenaltyTries", static_cast<double>(tries)}};
}

}  // namespace lwrl
