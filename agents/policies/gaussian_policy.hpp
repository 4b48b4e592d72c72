#pragma once
// Diagonal Gaussian policy pi(a|s) = N(mu_theta(s), diag(exp(2 log_std))) (paper, "Neural
// Networks for parametrized stochastic policies"; docs/algorithms.md: tanh MLP, state-
// independent log-std initialised from the config). LibTorch 1.13 has no torch::distributions:
// log-prob, entropy and KL are written out here.
#include "core/torch/torch_api.hpp"

#include <string>
#include <vector>

#include "agents/policies/policy_config.hpp"
#include "core/env.hpp"
#include "core/running_mean_std.hpp"
#include "nets/conv1d_encoder.hpp"
#include "nets/mlp.hpp"
#include "nets/ramp_heads.hpp"

namespace lwrl {

struct GaussianDist {
  torch::Tensor mean, log_std;  // both [B, A] (log_std expanded)
  // [B, A]: 1 where the action element acts, 0 where the env ignores it (padding, cells without
  // a metered ramp; EnvSpec::action_mask_feature). Undefined: every element acts. Log-probability,
  // entropy and KL sum over the acting elements only.
  torch::Tensor mask;
  GaussianDist rows(const torch::Tensor& index) const;  // the rows `index` of every tensor
  torch::Tensor sum_elements(const torch::Tensor& x) const;  // [B, A] -> [B], over acting elements
};

// Observations are normalised as (x - mean) / std, clipped to +-kObsClip.
constexpr double kObsClip = 10.0;
constexpr double kObsEps = 1e-8;
// The conv policy runs batches of more rows in blocks of this many (throughput, not values).
constexpr int64_t kConvChunkRows = 256;

class GaussianPolicyImpl : public torch::nn::Module {
 public:
  // InputError when the config does not fit the spec (e.g. conv without a [cells x features]
  // observation or without one controlled cell per action element).
  GaussianPolicyImpl(const PolicyConfig& cfg, const EnvSpec& spec);

  // obs: raw env observations [B, obs_shape...] (float32), normalised inside with the running
  // statistics (when normalize_obs). Policy space: the action box mapped affinely to [-1, 1]
  // per element (identity where a bound is infinite).
  GaussianDist dist(const torch::Tensor& obs);
  torch::Tensor sample(const GaussianDist& d, at::Generator& gen);                 // [B, A]
  // The rows [first, first + B) of a draw for `total` rows: a rank's share of the actions of
  // one process sampling all env slots with the same generator.
  torch::Tensor sample_rows(const GaussianDist& d, at::Generator& gen, int64_t first,
                            int64_t total);
  // The standard normal draw of sample_rows, and the action mean + sigma eps it makes.
  static torch::Tensor noise_rows(const GaussianDist& d, at::Generator& gen, int64_t first,
                                  int64_t total);
  static torch::Tensor from_noise(const GaussianDist& d, const torch::Tensor& eps);
  static torch::Tensor log_prob(const GaussianDist& d, const torch::Tensor& a);    // [B]
  static torch::Tensor log_prob_elements(const GaussianDist& d, const torch::Tensor& a);  // [B, A]
  static torch::Tensor entropy(const GaussianDist& d);                             // [B]
  // The entropy of the applied (policy-space) action, per row: entropy(d) for clip; for tanh
  // the change-of-variables estimate at the draws u [B, A] of d.
  torch::Tensor action_entropy(const GaussianDist& d, const torch::Tensor& u) const;
  static torch::Tensor kl(const GaussianDist& old_d, const GaussianDist& new_d);   // [B]
  torch::Tensor mean_action(const torch::Tensor& obs);         // [B, A], policy space, no grad
  // Gaussian draw (policy space) -> env units: clip or tanh (policy.squash), then the box.
  torch::Tensor to_env_action(const torch::Tensor& a) const;
  torch::Tensor regularizer();  // scalar: the MWR penalty (mwr heads) or 0
  // The exploration back to its start: log-std = config().init_log_std in every state.
  void reset_log_std();
  void update_normalizer(const torch::Tensor& obs);  // adds a batch [B, obs_shape...]
  // The rows the normaliser's statistics are over: [B, obs_size], or [real cells, features]
  // with obs_norm: feature.
  torch::Tensor normalizer_rows(const torch::Tensor& obs) const;
  // [B, A] action mask of raw observations (EnvSpec::action_mask_feature), undefined without.
  torch::Tensor action_mask(const torch::Tensor& obs) const;
  // Normalised observations as dist() sees them, [B, obs_size] (e.g. for baselines).
  torch::Tensor normalize(const torch::Tensor& obs) const;
  // Everything the optimisers update, W_0 of mwr heads included (only the penalty moves it).
  std::vector<torch::Tensor> trainable_parameters();

  const EnvSpec& spec() const { return spec_; }
  const PolicyConfig& config() const { return cfg_; }
  const RunningMeanStd& obs_stats() const { return rms_; }
  // Replaces the statistics (e.g. MPI-merged): obs_size values, or one per feature with
  // obs_norm: feature.
  void set_obs_stats(const RunningMeanStd& rms);
  int64_t obs_stats_dim() const;

  // The networks (exactly one of mlp / encoder+heads is set) and the normalisation buffers, for
  // the TorchScript export.
  Mlp mlp{nullptr};
  Conv1dEncoder encoder{nullptr};
  RampHeads heads{nullptr};
  torch::Tensor log_std;  // [A], undefined with per-ramp log-std heads
  torch::Tensor obs_mean, obs_std;  // [obs_size] buffers, from the running statistics
  torch::Tensor act_scale, act_offset, act_low, act_high;  // [A] buffers

 private:
  // normalised [B, obs_size] -> ramp outputs; valid [B, cells] (valid_cells) or undefined.
  RampOutput conv_forward(const torch::Tensor& x, const torch::Tensor& valid);
  torch::Tensor valid_cells(const torch::Tensor& obs) const;  // [B, cells] or undefined
  void refresh_obs_buffers();
  PolicyConfig cfg_;
  EnvSpec spec_;
  RunningMeanStd rms_;
  torch::Tensor controlled_index_;  // int64 [A]: spec_.controlled_cells (the action mask's cells)
  int64_t obs_size_, act_size_;
};
TORCH_MODULE(GaussianPolicy);

// Serialisation of everything (parameters, log-std, normaliser statistics) to bytes and back,
// for checkpoints. A foreign or corrupt blob, or one from a differently shaped policy, is an
// InputError naming `what`.
std::string policy_to_bytes(GaussianPolicy& p);
void policy_from_bytes(GaussianPolicy& p, const std::string& bytes, const std::string& what);

}  // namespace lwrl
