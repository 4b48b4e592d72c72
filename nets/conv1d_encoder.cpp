#include "nets/conv1d_encoder.hpp"

#include "core/error.hpp"
#include "nets/activation.hpp"

namespace lwrl {

Conv1dEncoderImpl::Conv1dEncoderImpl(int64_t in_channels, const std::vector<int>& channels,
                                     const std::vector<int>& kernels,
                                     const std::string& activation)
    : activation_(activation), in_channels_(in_channels) {
  check_activation(activation, "conv encoder");
  if (channels.empty() || channels.size() != kernels.size())
    throw InputError("conv encoder: `channels` and `kernels` must be non-empty lists of the "
                     "same length (got " + std::to_string(channels.size()) + " and " +
                     std::to_string(kernels.size()) + ")");
  if (in_channels <= 0) throw InputError("conv encoder: input channels must be positive");
  int64_t prev = in_channels;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    if (channels[i] <= 0) throw InputError("conv encoder: channels must be positive integers");
    if (kernels[i] <= 0 || kernels[i] % 2 == 0)
      throw InputError("conv encoder: kernels must be odd positive integers (same padding), got " +
                       std::to_string(kernels[i]));
    const int64_t pad = kernels[i] / 2;
    auto conv = register_module(
        "conv" + std::to_string(i),
        torch::nn::Conv1d(torch::nn::Conv1dOptions(prev, channels[i], kernels[i]).padding(pad)));
    layers_.push_back(conv);
    radius_ += pad;
    prev = channels[i];
  }
  out_channels_ = prev;
}

torch::Tensor Conv1dEncoderImpl::forward(const torch::Tensor& x) {
  torch::Tensor h = x;
  for (auto& conv : layers_) h = apply_activation(conv->forward(h), activation_);
  return h;
}

torch::Tensor Conv1dEncoderImpl::forward(const torch::Tensor& x, const torch::Tensor& valid) {
  if (!valid.defined()) return forward(x);
  torch::Tensor h = x * valid;
  for (auto& conv : layers_) h = apply_activation(conv->forward(h), activation_) * valid;
  return h;
}

}  // namespace lwrl
