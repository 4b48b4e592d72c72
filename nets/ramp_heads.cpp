#include "nets/ramp_heads.hpp"

#include <cmath>

#include "core/error.hpp"

namespace lwrl {

HeadSharing parse_head_sharing(const std::string& name) {
  if (name == "shared") return HeadSharing::shared;
  if (name == "independent") return HeadSharing::independent;
  if (name == "mwr") return HeadSharing::mwr;
  throw InputError("ramp heads: unknown sharing \"" + name +
                   "\" (expected shared, independent or mwr)");
}

std::string to_string(HeadSharing s) {
  switch (s) {
    case HeadSharing::shared: return "shared";
    case HeadSharing::independent: return "independent";
    case HeadSharing::mwr: return "mwr";
  }
  return "?";
}

RampHeadsImpl::RampHeadsImpl(int64_t features, const std::vector<int>& cells,
                             HeadSharing sharing, double mwr_alpha, bool log_std_head,
                             double init_scale, double init_log_std)
    : sharing_(sharing), alpha_(mwr_alpha), log_std_head_(log_std_head), features_(features),
      cells_(cells) {
  if (features <= 0) throw InputError("ramp heads: the feature count must be positive");
  if (cells.empty()) throw InputError("ramp heads: no controlled cells");
  if (mwr_alpha < 0) throw InputError("ramp heads: mwr_alpha must be non-negative");
  for (int c : cells)
    if (c < 0) throw InputError("ramp heads: negative controlled cell " + std::to_string(c));
  std::vector<int64_t> idx(cells.begin(), cells.end());
  cell_index_ = register_buffer("cell_index", torch::tensor(idx, torch::kInt64));

  const int64_t heads = sharing == HeadSharing::shared ? 1 : num_ramps();
  const double bound = init_scale / std::sqrt(static_cast<double>(features));
  auto make_weight = [&] { return torch::empty({heads, features}).uniform_(-bound, bound); };
  mean_weight = register_parameter("mean_weight", make_weight());
  mean_bias = register_parameter("mean_bias", torch::zeros({heads}));
  if (log_std_head) {
    log_std_weight = register_parameter("log_std_weight", make_weight());
    log_std_bias = register_parameter("log_std_bias", torch::full({heads}, init_log_std));
  }
  if (sharing == HeadSharing::mwr) {
    torch::NoGradGuard ng;
    ref_mean_weight = register_parameter("ref_mean_weight", mean_weight.mean(0).clone());
    ref_mean_bias = register_parameter("ref_mean_bias", mean_bias.mean(0, true).clone());
    if (log_std_head) {
      ref_log_std_weight = register_parameter("ref_log_std_weight", log_std_weight.mean(0).clone());
      ref_log_std_bias = register_parameter("ref_log_std_bias", log_std_bias.mean(0, true).clone());
    }
  }
}

void RampHeadsImpl::reset_log_std(double value) {
  if (!log_std_head_) return;
  torch::NoGradGuard ng;
  log_std_weight.zero_();
  log_std_bias.fill_(value);
  if (ref_log_std_weight.defined()) {
    ref_log_std_weight.zero_();
    ref_log_std_bias.fill_(value);
  }
}

RampOutput RampHeadsImpl::forward(const torch::Tensor& features) {
  TORCH_CHECK(features.dim() == 3 && features.size(1) == features_,
              "ramp heads: expected features [B, ", features_, ", N], got ", features.sizes());
  TORCH_CHECK(cell_index_.max().item<int64_t>() < features.size(2),
              "ramp heads: a controlled cell is beyond the ", features.size(2), " cells");
  // X[cell_j] for every ramp: [B, R, m]; W broadcasts over the ramps when shared.
  const torch::Tensor x = features.index_select(2, cell_index_).transpose(1, 2);
  RampOutput out;
  out.mean = (x * mean_weight).sum(-1) + mean_bias;
  if (log_std_head_) out.log_std = (x * log_std_weight).sum(-1) + log_std_bias;
  return out;
}

torch::Tensor RampHeadsImpl::mwr_penalty() {
  if (sharing_ != HeadSharing::mwr) return torch::zeros({});
  // alpha/2 * sum_j ||W_j - W_0||^2 (paper, MWR objective), bias included.
  torch::Tensor sq = (mean_weight - ref_mean_weight).pow(2).sum() +
                     (mean_bias - ref_mean_bias).pow(2).sum();
  if (log_std_head_)
    sq = sq + (log_std_weight - ref_log_std_weight).pow(2).sum() +
         (log_std_bias - ref_log_std_bias).pow(2).sum();
  return 0.5 * alpha_ * sq;
}

}  // namespace lwrl
