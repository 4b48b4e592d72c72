#include "algos/algorithm.hpp"

#include <sstream>

#include "algos/npo.hpp"
#include "algos/ppo_clip.hpp"
#include "algos/ppo_penalty.hpp"
#include "algos/vpg.hpp"
#include "core/error.hpp"

namespace lwrl {

UpdateData update_data(const Batch& batch, const Shard& shard, uint64_t seed) {
  UpdateData d;
  d.obs = batch.obs;
  d.actions = batch.actions;
  d.old_dist = {batch.means, batch.log_stds, batch.masks};
  d.old_log_probs = batch.log_probs;
  d.shard = shard;
  d.seed = seed;
  return d;
}

torch::Tensor surrogate_loss(GaussianPolicy& policy, const GaussianDist& dist,
                             const UpdateData& data, const AlgoConfig& cfg) {
  const torch::Tensor ratio =
      torch::exp(GaussianPolicyImpl::log_prob(dist, data.actions) - data.old_log_probs);
  const Shard& s = data.shard;
  return -s.mean(ratio * data.advantages) + s.once(policy->regularizer()) +
         distribution_terms(dist, cfg, s, s.global_rows);
}

torch::Tensor mean_bound_penalty(const torch::Tensor& mean, double bound,
                                 const torch::Tensor& mask) {
  const torch::Tensor p = torch::relu(mean.abs() - bound).square();
  if (!mask.defined()) return p.mean(-1);
  return (p * mask).sum(-1) / mask.sum(-1).clamp_min(1.0);
}

torch::Tensor distribution_terms(const GaussianDist& dist, const AlgoConfig& cfg,
                                 const Shard& shard, int64_t count) {
  torch::Tensor t = torch::zeros({}, dist.mean.options());
  if (cfg.entropy_coef > 0)
    t = t - cfg.entropy_coef * shard.mean(GaussianPolicyImpl::entropy(dist), count);
  if (cfg.mean_bound_coef > 0)
    t = t + cfg.mean_bound_coef *
                shard.mean(mean_bound_penalty(dist.mean, cfg.mean_bound, dist.mask), count);
  return t;
}

torch::Tensor mean_kl(const GaussianDist& old_dist, const GaussianDist& dist, const Shard& shard) {
  return shard.mean(GaussianPolicyImpl::kl(old_dist, dist));
}

std::unique_ptr<Algorithm> make_algorithm(const AlgoConfig& cfg, GaussianPolicy& policy) {
  if (cfg.name == "vpg") return std::make_unique<Vpg>(cfg, policy);
  if (cfg.name == "trpo" || cfg.name == "tnpg") return std::make_unique<Npo>(cfg);
  if (cfg.name == "ppo_clip") return std::make_unique<PpoClip>(cfg, policy);
  if (cfg.name == "ppo_penalty") return std::make_unique<PpoPenalty>(cfg);
  throw InputError("algo.name: unknown algorithm " + cfg.name);
}

std::string optimizer_to_bytes(torch::optim::Optimizer& opt) {
  torch::serialize::OutputArchive archive;
  opt.save(archive);
  std::ostringstream os;
  archive.save_to(os);
  return os.str();
}

void optimizer_from_bytes(torch::optim::Optimizer& opt, const std::string& bytes) {
  if (bytes.empty()) return;
  std::istringstream is(bytes);
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(is);
    opt.load(archive);
  } catch (const c10::Error& e) {
    throw InputError(std::string("checkpoint: cannot restore the optimiser state: ") +
                     e.what_without_backtrace());
  }
}

}  // namespace lwrl
