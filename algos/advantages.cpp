#include "algos/advantages.hpp"

#include <optional>

#include "core/advantage.hpp"

namespace lwrl {

namespace {
span<const float> floats(const torch::Tensor& t) {
  return {t.data_ptr<float>(), static_cast<std::size_t>(t.numel())};
}
}  // namespace

Advantages compute_advantages(GaussianPolicy& policy, Baseline& baseline, const Batch& b,
                              const AlgoConfig& cfg, const Shard& shard) {
  std::optional<torch::NoGradGuard> no_grad(std::in_place);
  const torch::Tensor obs_n = policy->normalize(b.obs);
  const torch::Tensor values = baseline.predict(obs_n, b.steps).contiguous();
  const torch::Tensor last_values =
      baseline.predict(policy->normalize(b.last_obs), b.last_steps).contiguous();
  torch::Tensor final_values = torch::zeros({b.env_steps()});
  if (!b.truncated_rows.empty()) {
    const torch::Tensor v =
        baseline.predict(policy->normalize(b.final_obs), b.final_steps).contiguous();
    final_values.index_put_({torch::tensor(b.truncated_rows)}, v);
  }
  torch::Tensor adv = torch::empty({b.env_steps()}), ret = torch::empty({b.env_steps()});
  GaeBatch g;
  g.T = b.T;
  g.N = b.N;
  g.rewards = floats(b.rewards);
  g.values = floats(values);
  g.final_values = floats(final_values);
  g.terminated = b.terminated;
  g.truncated = b.truncated;
  g.last_values = floats(last_values);
  compute_gae(g, cfg.discount, cfg.gae_lambda,
              {adv.data_ptr<float>(), static_cast<std::size_t>(adv.numel())},
              {ret.data_ptr<float>(), static_cast<std::size_t>(ret.numel())});
  Advantages out;
  const double var_ret = shard.variance(ret);
  out.explained_variance = var_ret > 0 ? 1.0 - shard.variance(ret - values) / var_ret : 0.0;
  out.returns = ret;
  out.advantages = cfg.center_advantages ? shard.standardize(adv, shard.global_rows) : adv;
  no_grad.reset();  // fitting a value network needs gradients
  baseline.fit(obs_n, b.steps, ret, shard);
  return out;
}

}  // namespace lwrl
