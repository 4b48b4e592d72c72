#include "algos/vpg.hpp"

namespace lwrl {

Vpg::Vpg(const AlgoConfig& cfg, GaussianPolicy& policy)
    : Algorithm(cfg),
      adam_(policy->trainable_parameters(), torch::optim::AdamOptions(cfg.learning_rate)) {}

UpdateStats Vpg::update(GaussianPolicy& policy, const UpdateData& data) {
  const Shard& s = data.shard;  // distributed: this rank's share, gradients summed over ranks
  // L = -mean(log pi(a|s) A) + regulariser + distribution terms: the same objective before and after.
  const auto pg_loss = [&](const GaussianDist& d) {
    return -s.mean(GaussianPolicyImpl::log_prob(d, data.actions) * data.advantages) +
           s.once(policy->regularizer()) + distribution_terms(d, cfg_, s, s.global_rows);
  };
  torch::Tensor loss = pg_loss(policy->dist(data.obs));
  adam_.zero_grad();
  loss.backward();
  s.sum_gradients(policy->trainable_parameters());
  adam_.step();
  torch::NoGradGuard g;
  const GaussianDist after = policy->dist(data.obs);
  const double loss_before = s.total(loss.item<double>());
  const double loss_after = s.total(pg_loss(after).item<double>());
  return {{"LossBefore", loss_before}, {"LossAfter", loss_after},
          {"MeanKL", s.total(mean_kl(data.old_dist, after, s).item<double>())},
          {"dLoss", loss_before - loss_after}};
}

}  // namespace lwrl
