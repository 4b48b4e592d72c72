#pragma once
// Parameters as one flat vector (the natural-gradient methods work on theta in R^n).
#include "core/torch/torch_api.hpp"

#include <vector>

namespace lwrl {

inline torch::Tensor flatten(const std::vector<torch::Tensor>& ts) {
  std::vector<torch::Tensor> flat;
  for (const auto& t : ts) flat.push_back(t.reshape({-1}));
  return torch::cat(flat);
}

// Gradients of `y` w.r.t. `params`, flat; parameters that y does not depend on get zeros.
inline torch::Tensor flat_grad(const torch::Tensor& y, const std::vector<torch::Tensor>& params,
                               bool create_graph = false, bool retain_graph = false) {
  auto grads = torch::autograd::grad({y}, params, {}, retain_graph || create_graph, create_graph,
                                     /*allow_unused=*/true);
  std::vector<torch::Tensor> flat;
  for (std::size_t i = 0; i < params.size(); ++i)
    flat.push_back(grads[i].defined() ? grads[i].reshape({-1})
                                      : torch::zeros({params[i].numel()}, params[i].options()));
  return torch::cat(flat);
}

inline torch::Tensor get_flat_params(const std::vector<torch::Tensor>& params) {
  torch::NoGradGuard g;
  return flatten(params).clone();
}

inline void set_flat_params(const std::vector<torch::Tensor>& params, const torch::Tensor& flat) {
  torch::NoGradGuard g;
  int64_t offset = 0;
  for (const auto& p : params) {
    const int64_t n = p.numel();
    p.copy_(flat.slice(0, offset, offset + n).view_as(p));
    offset += n;
  }
}

}  // namespace lwrl
