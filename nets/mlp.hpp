#pragma once
// Multi-layer perceptron: Linear layers with an activation between them, none after the last
// (paper, "Neural Networks for parametrized stochastic policies": 2x32 and 3x64, tanh).
#include "core/torch/torch_api.hpp"

#include <string>
#include <vector>

namespace lwrl {

class MlpImpl : public torch::nn::Module {
 public:
  // in -> hidden[0] -> ... -> hidden[k-1] -> out. The last layer's initial weights are multiplied
  // by `last_layer_scale` and its bias is zero (small initial outputs).
  MlpImpl(int64_t in, const std::vector<int>& hidden, int64_t out,
          const std::string& activation = "tanh", double last_layer_scale = 1.0);
  torch::Tensor forward(const torch::Tensor& x);  // [B, in] -> [B, out]

  const std::vector<torch::nn::Linear>& layers() const { return layers_; }
  const std::string& activation() const { return activation_; }
  int64_t in_features() const { return in_; }
  int64_t out_features() const { return out_; }

 private:
  std::vector<torch::nn::Linear> layers_;
  std::string activation_;
  int64_t in_, out_;
};
TORCH_MODULE(Mlp);

}  // namespace lwrl
