#include "agents/policies/transfer.hpp"

#include "core/error.hpp"

namespace lwrl {

bool same_layout(const EnvSpec& a, const EnvSpec& b) {
  return a.observation.shape == b.observation.shape && a.controlled_cells == b.controlled_cells &&
         a.action.low == b.action.low && a.action.high == b.action.high;
}

GaussianPolicy transfer_policy(GaussianPolicy& source, const EnvSpec& target,
                               const RunningMeanStd& target_obs_stats) {
  return transfer_policy(source, target, target_obs_stats, source->config());
}

GaussianPolicy transfer_policy(GaussianPolicy& source, const EnvSpec& target,
                               const RunningMeanStd& target_obs_stats, const PolicyConfig& cfg) {
  const std::string what = "transfer of a policy for " + source->spec().name + " to " + target.name;
  if (!source->encoder)
    throw InputError(what + ": only conv policies transfer (an MLP's input is the size of the "
                     "corridor it was trained on)");
  if (source->heads->sharing() == HeadSharing::independent)
    throw InputError(what + ": independent heads have no head for a ramp of another corridor "
                     "(shared and mwr heads transfer)");
  const auto& src_shape = source->spec().observation.shape;
  const auto& dst_shape = target.observation.shape;
  if (dst_shape.size() != 2)
    throw InputError(what + ": the target's observation " + target.observation.describe() +
                     " is not [cells x features] (a conv policy meters a corridor)");
  if (dst_shape[1] != src_shape[1])
    throw InputError(what + ": the target has " + std::to_string(dst_shape[1]) +
                     " features per cell, the source " + std::to_string(src_shape[1]));
  const PolicyConfig& src_cfg = source->config();
  if (cfg.channels != src_cfg.channels || cfg.kernels != src_cfg.kernels ||
      cfg.activation != src_cfg.activation || cfg.per_ramp_log_std != src_cfg.per_ramp_log_std ||
      cfg.obs_norm != src_cfg.obs_norm)
    throw InputError(what + ": the target policy's network (channels, kernels, activation, "
                     "per_ramp_log_std, obs_norm) differs from the source's");
  GaussianPolicy out(cfg, target);
  if (static_cast<int64_t>(target_obs_stats.dim()) != out->obs_stats_dim())
    throw InputError(what + ": observation statistics of size " +
                     std::to_string(target_obs_stats.dim()) + ", the target policy needs " +
                     std::to_string(out->obs_stats_dim()));
  torch::NoGradGuard ng;
  // Encoder: the same weights, whatever the number of cells.
  auto src_enc = source->encoder->named_parameters();
  for (auto& kv : out->encoder->named_parameters()) kv.value().copy_(src_enc[kv.key()]);
  // Heads: shared as they are; mwr: W_0, b_0 for every target ramp (and as the new W_0).
  RampHeadsImpl& s = *source->heads;
  RampHeadsImpl& d = *out->heads;
  const auto place = [](torch::Tensor& dst, const torch::Tensor& src) {
    dst.copy_(src.reshape({1, -1}).expand_as(dst.reshape({dst.size(0), -1})).reshape(dst.sizes()));
  };
  // The one head every target ramp starts from: the shared head, or MWR's reference.
  const bool shared = s.sharing() == HeadSharing::shared;
  const torch::Tensor w = shared ? s.mean_weight : s.ref_mean_weight;
  const torch::Tensor b = shared ? s.mean_bias : s.ref_mean_bias;
  place(d.mean_weight, w);
  place(d.mean_bias, b);
  if (d.ref_mean_weight.defined()) {  // target mwr: W_0 = that head too
    d.ref_mean_weight.copy_(w.reshape(d.ref_mean_weight.sizes()));
    d.ref_mean_bias.copy_(b.reshape(d.ref_mean_bias.sizes()));
  }
  if (s.has_log_std_head()) {
    const torch::Tensor lw = shared ? s.log_std_weight : s.ref_log_std_weight;
    const torch::Tensor lb = shared ? s.log_std_bias : s.ref_log_std_bias;
    place(d.log_std_weight, lw);
    place(d.log_std_bias, lb);
    if (d.ref_log_std_weight.defined()) {
      d.ref_log_std_weight.copy_(lw.reshape(d.ref_log_std_weight.sizes()));
      d.ref_log_std_bias.copy_(lb.reshape(d.ref_log_std_bias.sizes()));
    }
  }
  if (source->log_std.defined()) out->log_std.fill_(source->log_std.mean().item<double>());
  out->set_obs_stats(target_obs_stats);
  return out;
}

}  // namespace lwrl
