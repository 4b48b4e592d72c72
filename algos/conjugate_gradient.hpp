#pragma once
// Conjugate gradient for A x = b with A symmetric positive definite, given only the product
// v -> A v (Hestenes & Stiefel 1952; Nocedal & Wright, Algorithm 5.2). Exact in at most n
// iterations for an n x n system, up to rounding.
#include "core/torch/torch_api.hpp"

#include <functional>

namespace lwrl {

torch::Tensor conjugate_gradient(const std::function<torch::Tensor(const torch::Tensor&)>& Avp,
                                 const torch::Tensor& b, int iterations,
                                 double residual_tol = 1e-10);

}  // namespace lwrl
