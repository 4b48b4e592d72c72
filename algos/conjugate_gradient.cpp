#include "algos/conjugate_gradient.hpp"

namespace lwrl {

torch::Tensor conjugate_gradient(const std::function<torch::Tensor(const torch::Tensor&)>& Avp,
                                 const torch::Tensor& b, int iterations, double residual_tol) {
  torch::Tensor x = torch::zeros_like(b);
  torch::Tensor r = b.clone();  // residual b - A x
  torch::Tensor p = b.clone();  // search direction
  double rr = r.dot(r).item<double>();
  for (int k = 0; k < iterations && rr > residual_tol; ++k) {
    const torch::Tensor Ap = Avp(p);
    const double alpha = rr / (p.dot(Ap).item<double>() + 1e-30);
    x.add_(p, alpha);
    r.sub_(Ap, alpha);
    const double rr_new = r.dot(r).item<double>();
    p = r + (rr_new / rr) * p;
    rr = rr_new;
  }
  return x;
}

}  // namespace lwrl
