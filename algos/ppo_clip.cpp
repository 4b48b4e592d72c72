#include "algos/ppo_clip.hpp"

#include <sstream>

#include "algos/flat_params.hpp"

namespace lwrl {

torch::Tensor ppo_clip_loss(const torch::Tensor& log_probs, const torch::Tensor& old_log_probs,
                            const torch::Tensor& advantages, double clip_range) {
  const torch::Tensor ratio = torch::exp(log_probs - old_log_probs);
  const torch::Tensor unclipped = ratio * advantages;
  const torch::Tensor clipped = torch::clamp(ratio, 1.0 - clip_range, 1.0 + clip_range) * advantages;
  return -torch::min(unclipped, clipped).mean();
}

PpoClip::PpoClip(const AlgoConfig& cfg, GaussianPolicy& policy)
    : Algorithm(cfg),
      adam_(policy->trainable_parameters(),
            torch::optim::AdamOptions(cfg.learning_rate).eps(1e-5)) {}

UpdateStats PpoClip::update(GaussianPolicy& policy, const UpdateData& data) {
  const int64_t B = data.obs.size(0);
  const int64_t mb = std::max<int64_t>(1, B / cfg_.minibatches);
  auto gen = at::detail::createCPUGenerator(0x5eed0000ull + static_cast<uint64_t>(updates_++));
  const auto params = policy->trainable_parameters();
  double loss_before = 0, last_loss = 0, clip_fraction = 0;
  int64_t minibatch_count = 0;
  int epochs_done = 0;
  {
    torch::NoGradGuard g;
    loss_before = ppo_clip_loss(GaussianPolicyImpl::log_prob(policy->dist(data.obs), data.actions),
                                data.old_log_probs, data.advantages, cfg_.clip_range)
                      .item<double>() + policy->regularizer().item<double>();
  }
  for (int epoch = 0; epoch < cfg_.epochs; ++epoch) {
    const torch::Tensor perm = torch::randperm(B, gen, torch::kLong);
    for (int64_t start = 0; start + mb <= B; start += mb) {
      const torch::Tensor idx = perm.narrow(0, start, mb);
      const torch::Tensor obs = data.obs.index_select(0, idx);
      torch::Tensor adv = data.advantages.index_select(0, idx);
      if (cfg_.normalize_minibatch_advantages && mb > 1)
        adv = (adv - adv.mean()) / (adv.std() + 1e-8);
      const GaussianDist d = policy->dist(obs);
      const torch::Tensor logp = GaussianPolicyImpl::log_prob(d, data.actions.index_select(0, idx));
      const torch::Tensor old_logp = data.old_log_probs.index_select(0, idx);
      torch::Tensor loss = ppo_clip_loss(logp, old_logp, adv, cfg_.clip_range) +
                           policy->regularizer();
      if (cfg_.entropy_coef > 0)
        loss = loss - cfg_.entropy_coef * GaussianPolicyImpl::entropy(d).mean();
      adam_.zero_grad();
      loss.backward();
      if (cfg_.max_grad_norm > 0) torch::nn::utils::clip_grad_norm_(params, cfg_.max_grad_norm);
      adam_.step();
      last_loss = loss.item<double>();
      {
        torch::NoGradGuard g;
        clip_fraction += ((torch::exp(logp - old_logp) - 1.0).abs() > cfg_.clip_range)
                             .to(torch::kFloat32).mean().item<double>();
      }
      ++minibatch_count;
    }
    ++epochs_done;
    if (cfg_.target_kl > 0) {
      torch::NoGradGuard g;
      const double kl = mean_kl(data.old_dist, policy->dist(data.obs)).item<double>();
      if (kl > 1.5 * cfg_.target_kl) break;
    }
  }
  torch::NoGradGuard g;
  const GaussianDist after = policy->dist(data.obs);
  const double loss_after =
      ppo_clip_loss(GaussianPolicyImpl::log_prob(after, data.actions), data.old_log_probs,
                    data.advantages, cfg_.clip_range).item<double>() +
      policy->regularizer().item<double>();
  return {{"LossBefore", loss_before},
          {"LossAfter", loss_after},
          {"dLoss", loss_before - loss_after},
          {"MeanKL", mean_kl(data.old_dist, after).item<double>()},
          {"ClipFraction", minibatch_count ? clip_fraction / minibatch_count : 0.0},
          {"Epochs", static_cast<double>(epochs_done)},
          {"LastMinibatchLoss", last_loss}};
}

std::string PpoClip::state_to_bytes() {
  return std::to_string(updates_) + "\n" + optimizer_to_bytes(adam_);
}

void PpoClip::state_from_bytes(const std::string& b) {
  if (b.empty()) return;
  const auto nl = b.find('\n');
  updates_ = std::stoll(b.substr(0, nl));
  optimizer_from_bytes(adam_, b.substr(nl + 1));
}

}  // namespace lwrl
