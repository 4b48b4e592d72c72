#pragma once
// The experiment's `policy:` section (paper, "Neural Networks for parametrized stochastic
// policies" and "Mutual Weight Regularization"; docs/algorithms.md).
#include <string>
#include <vector>

#include "core/config.hpp"

namespace lwrl {

struct PolicyConfig {
  std::string network = "mlp";  // "mlp" | "conv"
  std::vector<int> hidden = {32, 32};
  std::string activation = "tanh";                                // mlp and conv
  std::vector<int> channels = {16, 16, 8}, kernels = {5, 5, 5};   // conv (3 layers)
  std::string heads = "shared";  // "shared" | "independent" | "mwr"  (conv only)
  double mwr_alpha = 1.0;
  double init_log_std = 0.0, min_log_std = -5.0;
  // conv only: true -> each ramp head also outputs a state-dependent log-std (same sharing as
  // the mean); false -> a state-independent log-std parameter per action element.
  bool per_ramp_log_std = false;
  bool normalize_obs = true;
  // "element": statistics per observation element (per cell and feature: a policy for one
  // corridor); "feature": per feature over every real cell, so that the same numbers normalise
  // any corridor (the generalist policy; needs a [cells x features] observation).
  std::string obs_norm = "element";
  double last_layer_scale = 0.01;
  // Initial policy-space mean (the output bias): 0 is the middle of the action box, 1 its top
  // (for ramp metering: start from the maximum rate, i.e. from no metering).
  double init_mean = 0.0;  // initial output-layer weights x this: means start near 0
  // How a Gaussian draw u becomes an action in the box: "clip" applies clip(u) (the paper's
  // Gaussian policy), "tanh" applies tanh(u), a squashed Gaussian (SAC's bounded actions):
  // every draw moves the applied action and the deterministic action tanh(mu) is the median
  // of the applied one. With tanh, init_mean is the mean of u (applied: tanh(init_mean)).
  std::string squash = "clip";
  // true: the mean is tanh of the network's output, so it stays inside the box [-1, 1] of
  // policy space; the Gaussian draw around it is still clipped (or squashed). A mean cannot then
  // leave the box, where clipped draws carry no gradient and the policy stops metering for good;
  // init_mean must lie in (-1, 1) and is the initial mean itself.
  bool bounded_mean = false;
  static PolicyConfig read(const Config& section);  // defaults for every key
};

}  // namespace lwrl
