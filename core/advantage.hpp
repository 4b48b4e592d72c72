#pragma once
// Discounted sums and Generalised Advantage Estimation (Schulman et al. 2016, eq. 16):
//   delta_t = r_t + gamma V(s_{t+1}) (1 - terminated_t) - V(s_t)
//   A_t     = delta_t + gamma lambda (1 - done_t) A_{t+1}
// A time-truncated step (done, not terminated) bootstraps from V of its final observation.
#include <cstdint>
#include <vector>

#include "core/span.hpp"

namespace lwrl {

// y_t = sum_k gamma^k x_{t+k} over one episode.
std::vector<double> discount_cumsum(span<const double> x, double gamma);

// Time-major batch of T steps of N envs; index t * N + i.
struct GaeBatch {
  int T = 0, N = 0;
  span<const float> rewards;           // r_t
  span<const float> values;            // V(s_t)
  span<const float> final_values;      // V(final obs) where truncated_t, ignored elsewhere
  span<const uint8_t> terminated, truncated;
  span<const float> last_values;       // N values V(s_T) after the last step (if not done)
};

// Writes advantages and returns (advantages + values), each T * N.
void compute_gae(const GaeBatch& b, double gamma, double lambda, span<float> advantages,
                 span<float> returns);

}  // namespace lwrl
