#pragma once
// Advantages of a batch: baseline values, GAE (core/advantage.hpp), optional centring; then the
// baseline is refitted on the lambda-returns, after the advantages were computed (as rllab).
// Distributed: GAE runs on each rank's own episodes; statistics and the fit span all ranks.
#include "core/torch/torch_api.hpp"

#include "agents/policies/baseline.hpp"
#include "agents/policies/gaussian_policy.hpp"
#include "algos/algo_config.hpp"
#include "algos/batch.hpp"

namespace lwrl {

struct Advantages {
  torch::Tensor advantages;  // [T N], centred when configured
  torch::Tensor returns;     // [T N], lambda-returns (uncentred advantages + values)
  double explained_variance = 0.0;  // of the baseline's values before the refit
};

Advantages compute_advantages(GaussianPolicy& policy, Baseline& baseline, const Batch& batch,
                              const AlgoConfig& cfg, const Shard& shard = {});

}  // namespace lwrl
