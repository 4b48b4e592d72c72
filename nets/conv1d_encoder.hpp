#pragma once
// Conv1D feature encoder over the cells of a discretized road (paper, Mutual Weight
// Regularization: "3 convolutional layers ... create local features"). Same padding (zeros,
// odd kernels), an activation after every layer: [B, C_in, N] -> [B, m, N], m = channels.back().
#include "core/torch/torch_api.hpp"

#include <string>
#include <vector>

namespace lwrl {

class Conv1dEncoderImpl : public torch::nn::Module {
 public:
  // channels[i], kernels[i]: output channels and (odd) kernel size of layer i. InputError on
  // empty or mismatched lists, non-positive channels or even kernels.
  Conv1dEncoderImpl(int64_t in_channels, const std::vector<int>& channels,
                    const std::vector<int>& kernels, const std::string& activation = "tanh");
  torch::Tensor forward(const torch::Tensor& x);
  // valid [B, 1, N]: 1 on real cells, 0 on padding. Every layer's output is zeroed on the
  // padding, so a padded road gives, on its real cells, what the road alone gives (the zero
  // padding of "same" convolutions). Undefined: forward(x).
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& valid);

  int64_t in_channels() const { return in_channels_; }
  int64_t out_channels() const { return out_channels_; }
  // Cells on each side whose outputs depend on the zero padding: sum_i (k_i - 1) / 2.
  int64_t receptive_radius() const { return radius_; }
  const std::vector<torch::nn::Conv1d>& layers() const { return layers_; }
  const std::string& activation() const { return activation_; }

 private:
  std::vector<torch::nn::Conv1d> layers_;
  std::string activation_;
  int64_t in_channels_, out_channels_, radius_ = 0;
};
TORCH_MODULE(Conv1dEncoder);

}  // namespace lwrl
