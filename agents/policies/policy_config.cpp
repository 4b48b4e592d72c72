#include "agents/policies/policy_config.hpp"

#include <cmath>

namespace lwrl {

PolicyConfig PolicyConfig::read(const Config& s) {
  PolicyConfig c;
  c.network = s.choice("network", c.network, {"mlp", "conv"});
  c.hidden = s.get<std::vector<int>>("hidden", c.hidden, at_least(1));
  c.activation = s.choice("activation", c.activation, {"tanh", "relu", "elu", "sigmoid"});
  c.channels = s.get<std::vector<int>>("channels", c.channels, at_least(1));
  c.kernels = s.get<std::vector<int>>("kernels", c.kernels, at_least(1));
  if (c.channels.empty()) s.fail("channels", "expected a non-empty list of channel counts");
  if (c.kernels.size() != c.channels.size())
    s.fail("kernels", "expected one kernel size per entry of `channels` (" +
                          std::to_string(c.channels.size()) + "), got " +
                          std::to_string(c.kernels.size()));
  for (int k : c.kernels)
    if (k % 2 == 0) s.fail("kernels", "expected odd kernel sizes (same padding), got " +
                                          std::to_string(k));
  c.heads = s.choice("heads", c.heads, {"shared", "independent", "mwr"});
  c.mwr_alpha = s.get<double>("mwr_alpha", c.mwr_alpha, non_negative());
  c.init_log_std = s.get<double>("init_log_std", c.init_log_std, between(-20, 5));
  c.min_log_std = s.get<double>("min_log_std", c.min_log_std, between(-20, 5));
  if (c.init_log_std < c.min_log_std)
    s.fail("init_log_std", "expected init_log_std >= min_log_std (" +
                               std::to_string(c.min_log_std) + ")");
  c.per_ramp_log_std = s.get<bool>("per_ramp_log_std", c.per_ramp_log_std);
  c.normalize_obs = s.get<bool>("normalize_obs", c.normalize_obs);
  c.obs_norm = s.choice("obs_norm", c.obs_norm, {"element", "feature"});
  c.last_layer_scale = s.get<double>("last_layer_scale", c.last_layer_scale, positive());
  c.init_mean = s.get<double>("init_mean", c.init_mean);
  c.squash = s.choice("squash", c.squash, {"clip", "tanh"});
  c.bounded_mean = s.get<bool>("bounded_mean", c.bounded_mean);
  if (c.bounded_mean && !(std::abs(c.init_mean) < 1.0))
    s.fail("init_mean", "expected a value in (-1, 1) with bounded_mean: true (the mean is tanh of "
                        "the output), got " + std::to_string(c.init_mean));
  return c;
}

}  // namespace lwrl
