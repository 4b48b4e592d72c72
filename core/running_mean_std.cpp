#include "core/running_mean_std.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lwrl {

std::vector<double> RunningMeanStd::var() const {
  std::vector<double> v(dim(), 1.0);
  if (count_ > 0)
    for (std::size_t j = 0; j < dim(); ++j) v[j] = m2_[j] / count_;
  return v;
}

void RunningMeanStd::update(span<const float> x, std::size_t rows) {
  const std::size_t d = dim();
  if (x.size() != rows * d) throw std::invalid_argument("RunningMeanStd::update: size mismatch");
  if (rows == 0) return;
  std::vector<double> bmean(d, 0.0), bm2(d, 0.0);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t j = 0; j < d; ++j) bmean[j] += x[r * d + j];
  for (auto& m : bmean) m /= static_cast<double>(rows);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t j = 0; j < d; ++j) {
      const double dx = x[r * d + j] - bmean[j];
      bm2[j] += dx * dx;
    }
  merge(static_cast<double>(rows), bmean, bm2);
}

void RunningMeanStd::merge(double n_b, const std::vector<double>& mean_b,
                           const std::vector<double>& m2_b) {
  if (mean_b.size() != dim() || m2_b.size() != dim())
    throw std::invalid_argument("RunningMeanStd::merge: dimension mismatch");
  if (n_b <= 0) return;
  const double n_a = count_, n = n_a + n_b;
  for (std::size_t j = 0; j < dim(); ++j) {
    const double delta = mean_b[j] - mean_[j];
    mean_[j] += delta * n_b / n;
    m2_[j] += m2_b[j] + delta * delta * n_a * n_b / n;
  }
  count_ = n;
}

void RunningMeanStd::normalize(span<float> x, double clip, double eps) const {
  const std::size_t d = dim();
  const auto v = var();
  std::vector<double> inv(d);
  for (std::size_t j = 0; j < d; ++j) inv[j] = 1.0 / std::sqrt(v[j] + eps);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::size_t j = i % d;
    const double z = (x[i] - mean_[j]) * inv[j];
    x[i] = static_cast<float>(std::clamp(z, -clip, clip));
  }
}

}  // namespace lwrl
