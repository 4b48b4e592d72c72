#include "nets/mlp.hpp"

#include "core/error.hpp"
#include "nets/activation.hpp"

namespace lwrl {

MlpImpl::MlpImpl(int64_t in, const std::vector<int>& hidden, int64_t out,
                 const std::string& activation, double last_layer_scale)
    : activation_(activation), in_(in), out_(out) {
  check_activation(activation, "mlp");
  if (in <= 0 || out <= 0) throw InputError("mlp: input and output sizes must be positive");
  int64_t prev = in;
  std::vector<int64_t> sizes(hidden.begin(), hidden.end());
  sizes.push_back(out);
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    if (sizes[i] <= 0) throw InputError("mlp: hidden sizes must be positive integers");
    auto layer = register_module("linear" + std::to_string(i),
                                 torch::nn::Linear(prev, sizes[i]));
    layers_.push_back(layer);
    prev = sizes[i];
  }
  torch::NoGradGuard ng;
  layers_.back()->weight.mul_(last_layer_scale);
  layers_.back()->bias.zero_();
}

torch::Tensor MlpImpl::forward(const torch::Tensor& x) {
  torch::Tensor h = x;
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    h = layers_[i]->forward(h);
    if (i + 1 < layers_.size()) h = apply_activation(h, activation_);
  }
  return h;
}

}  // namespace lwrl
