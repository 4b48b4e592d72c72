#include "algos/vpg.hpp"

namespace lwrl {

Vpg::Vpg(const AlgoConfig& cfg, GaussianPolicy& policy)
    : Algorithm(cfg),
      adam_(policy->trainable_parameters(), torch::optim::AdamOptions(cfg.learning_rate)) {}

UpdateStats Vpg::update(GaussianPolicy& policy, const UpdateData& data) {
  const GaussianDist d = policy->dist(data.obs);
  torch::Tensor loss = -(GaussianPolicyImpl::log_prob(d, data.actions) * data.advantages).mean() +
                       policy->regularizer();
  if (cfg_.entropy_coef > 0) loss = loss - cfg_.entropy_coef * GaussianPolicyImpl::entropy(d).mean();
  adam_.zero_grad();
  loss.backward();
  adam_.step();
  torch::NoGradGuard g;
  const GaussianDist after = policy->dist(data.obs);
  const double loss_after =
      (-(GaussianPolicyImpl::log_prob(after, data.actions) * data.advantages).mean() +
       policy->regularizer()).item<double>();
  return {{"LossBefore", loss.item<double>()}, {"LossAfter", loss_after},
          {"MeanKL", mean_kl(data.old_dist, after).item<double>()},
          {"dLoss", loss.item<double>() - loss_after}};
}

}  // namespace lwrl
