#pragma once
// State-value baselines for advantage estimates (docs/algorithms.md): rllab's linear feature
// baseline (ridge regression), a value network (MLP or conv encoder), or zero.
#include "core/torch/torch_api.hpp"

#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/env.hpp"
#include "core/torch/shard.hpp"

namespace lwrl {

class Baseline {
 public:
  virtual ~Baseline() = default;
  // obs: normalised obs [B, obs_shape...]; t: time step within the episode [B] (float)
  virtual torch::Tensor predict(const torch::Tensor& obs, const torch::Tensor& t) = 0;  // [B]
  // In distributed training the rows are this rank's share of the batch and the fit is the
  // one of the whole batch (sums over the ranks), identical on every rank.
  virtual void fit(const torch::Tensor& obs, const torch::Tensor& t, const torch::Tensor& returns,
                   const Shard& shard = {}) = 0;
  virtual std::string to_bytes() = 0;
  virtual void from_bytes(const std::string& bytes) = 0;  // InputError on a foreign blob
};

struct BaselineConfig {   // the experiment's `baseline:` section
  std::string type = "linear";  // "linear" | "value_net" | "zero"
  double ridge = 1e-5;          // linear: initial ridge coefficient (x10 while ill-posed)
  // value_net
  std::string network = "mlp";  // "mlp" | "conv" (conv needs a [cells x features] obs)
  std::vector<int> hidden = {32, 32};
  std::vector<int> channels = {16, 16, 8}, kernels = {5, 5, 5};
  std::string activation = "tanh";
  double learning_rate = 1e-3;  // Adam
  int epochs = 5;               // passes over the batch per fit
  int minibatch_size = 256;
  uint64_t seed = 0;            // minibatch shuffling
  static BaselineConfig read(const Config& section);
};

std::unique_ptr<Baseline> make_baseline(const BaselineConfig& cfg, const EnvSpec& spec);

// rllab's LinearFeatureBaseline features of a batch: [o, o^2 with o = clip(obs, +-10), t/100, (t/100)^2,
// (t/100)^3, 1], as a [B, 2 * obs_size + 4] float64 tensor.
torch::Tensor linear_baseline_features(const torch::Tensor& obs, const torch::Tensor& t);

}  // namespace lwrl
