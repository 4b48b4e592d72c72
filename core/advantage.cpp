#include "core/advantage.hpp"

#include <stdexcept>

namespace lwrl {

std::vector<double> discount_cumsum(span<const double> x, double gamma) {
  std::vector<double> y(x.size());
  double acc = 0.0;
  for (std::size_t k = x.size(); k-- > 0;) {
    acc = x[k] + gamma * acc;
    y[k] = acc;
  }
  return y;
}

void compute_gae(const GaeBatch& b, double gamma, double lambda, span<float> advantages,
                 span<float> returns) {
  const std::size_t n = static_cast<std::size_t>(b.T) * b.N;
  if (b.rewards.size() != n || b.values.size() != n || b.terminated.size() != n ||
      b.truncated.size() != n || b.final_values.size() != n ||
      b.last_values.size() != static_cast<std::size_t>(b.N) || advantages.size() != n ||
      returns.size() != n)
    throw std::invalid_argument("compute_gae: inconsistent batch sizes");
  for (int i = 0; i < b.N; ++i) {
    double next_adv = 0.0;
    double next_value = b.last_values[i];
    for (int t = b.T - 1; t >= 0; --t) {
      const std::size_t k = static_cast<std::size_t>(t) * b.N + i;
      const bool term = b.terminated[k], trunc = b.truncated[k] && !term;
      double v_next = next_value;
      if (term) v_next = 0.0;
      else if (trunc) v_next = b.final_values[k];
      const double delta = b.rewards[k] + gamma * v_next - b.values[k];
      const double carry = (term || trunc) ? 0.0 : next_adv;
      const double adv = delta + gamma * lambda * carry;
      advantages[k] = static_cast<float>(adv);
      returns[k] = static_cast<float>(adv + b.values[k]);
      next_adv = adv;
      next_value = b.values[k];
    }
  }
}

}  // namespace lwrl
