#pragma once
// A batch of experience: T steps of N envs, time-major (row t * N + i).
#include "core/torch/torch_api.hpp"

#include <cstdint>
#include <vector>

#include "core/traffic_metrics.hpp"

namespace lwrl {

struct Batch {
  int T = 0, N = 0;
  torch::Tensor obs;        // [T N, obs_shape...] raw observations
  torch::Tensor actions;    // [T N, A] policy-space actions that were sampled
  torch::Tensor log_probs;  // [T N] log pi_old(a | s) at sampling
  torch::Tensor means, log_stds;  // [T N, A] pi_old at sampling: the policy that acted
  torch::Tensor masks;            // [T N, A] its action mask (GaussianDist::mask), or undefined
  torch::Tensor rewards;    // [T N]
  torch::Tensor steps;      // [T N] time step within the episode (float), for baselines
  std::vector<uint8_t> terminated, truncated;  // [T N]
  std::vector<int64_t> truncated_rows;         // rows whose episode hit the time limit
  torch::Tensor final_obs, final_steps;        // [rows, ...]: the last obs of those episodes
  torch::Tensor last_obs, last_steps;          // [N, ...]: the obs after the last step
  // Episodes completed within the batch.
  std::vector<double> episode_returns;
  std::vector<int> episode_lengths;
  std::vector<TrafficMetrics> episode_metrics;
  int64_t env_steps() const { return static_cast<int64_t>(T) * N; }
};

}  // namespace lwrl
