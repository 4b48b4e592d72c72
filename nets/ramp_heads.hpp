#pragma once
// Per-ramp last layer over the encoder features X at the controlled cells (paper, "Mutual Weight
// Regularization"; docs/algorithms.md): y_j = <W_j, X[cell_j]> + b_j.
//   shared:      one (W, b) for every ramp (the paper's NoMWR)
//   independent: one (W_j, b_j) per ramp
//   mwr:         (W_j, b_j) per ramp plus a reference (W_0, b_0) not used for control, and
//                mwr_penalty() = alpha/2 * sum_j (||W_j - W_0||^2 + (b_j - b_0)^2)
// Optionally a second output per ramp (a state-dependent log-std) with the same sharing.
#include "core/torch/torch_api.hpp"

#include <string>
#include <vector>

namespace lwrl {

enum class HeadSharing { shared, independent, mwr };
HeadSharing parse_head_sharing(const std::string& name);  // InputError on an unknown name
std::string to_string(HeadSharing s);

struct RampOutput {
  torch::Tensor mean;     // [B, R]
  torch::Tensor log_std;  // [B, R], undefined without a log-std head
};

class RampHeadsImpl : public torch::nn::Module {
 public:
  // features: m; cells: the cell of each ramp (R = cells.size()). Initial W ~ U(+-1/sqrt(m)) *
  // init_scale (independently per head), b = 0; the log-std head's bias starts at init_log_std.
  // With mwr, W_0 starts at the mean of the W_j.
  RampHeadsImpl(int64_t features, const std::vector<int>& cells, HeadSharing sharing,
                double mwr_alpha = 1.0, bool log_std_head = false, double init_scale = 0.01,
                double init_log_std = 0.0);
  RampOutput forward(const torch::Tensor& features);  // [B, m, N] -> per-ramp outputs

  // The MWR penalty (a scalar; zero, without graph, for shared and independent heads).
  torch::Tensor mwr_penalty();
  // The log-std head (and its MWR reference) back to a constant log-std in every state:
  // bias = value, weights = 0. No-op without a log-std head.
  void reset_log_std(double value);

  HeadSharing sharing() const { return sharing_; }
  double mwr_alpha() const { return alpha_; }
  int64_t num_ramps() const { return static_cast<int64_t>(cells_.size()); }
  int64_t num_features() const { return features_; }
  const std::vector<int>& cells() const { return cells_; }
  bool has_log_std_head() const { return log_std_head_; }

  // Parameters: mean_weight [H, m], mean_bias [H] with H = 1 (shared) or R; the same for
  // log_std_weight / log_std_bias; mwr adds ref_mean_weight [m], ref_mean_bias [1] (and ref_log_std_*).
  torch::Tensor mean_weight, mean_bias, log_std_weight, log_std_bias;
  torch::Tensor ref_mean_weight, ref_mean_bias, ref_log_std_weight, ref_log_std_bias;

 private:
  HeadSharing sharing_;
  double alpha_;
  bool log_std_head_;
  int64_t features_;
  std::vector<int> cells_;
  torch::Tensor cell_index_;  // int64 [R]
};
TORCH_MODULE(RampHeads);

}  // namespace lwrl
