#include "algos/npo.hpp"

#include <cmath>

#include "algos/conjugate_gradient.hpp"
#include "algos/flat_params.hpp"

namespace lwrl {

FisherVectorProduct::FisherVectorProduct(GaussianPolicy& policy, const torch::Tensor& obs,
                                         const GaussianDist& old_dist,
                                         const std::vector<torch::Tensor>& params, double damping,
                                         const Shard& shard, int64_t count,
                                         const torch::Tensor& penalty)
    : params_(params), damping_(damping), shard_(shard) {
  const torch::Tensor kl =
      shard.mean(GaussianPolicyImpl::kl(old_dist, policy->dist(obs)), count);
  grad_kl_ = flat_grad(kl, params_, /*create_graph=*/true);
  if (penalty.defined() && penalty.requires_grad())
    grad_penalty_ = flat_grad(penalty, params_, /*create_graph=*/true);
}

torch::Tensor FisherVectorProduct::operator()(const torch::Tensor& v) const {
  const torch::Tensor gv = (grad_kl_ * v.detach()).sum();
  torch::Tensor hv = shard_.total(flat_grad(gv, params_, false, /*retain_graph=*/true)) + damping_ * v;
  if (grad_penalty_.defined() && grad_penalty_.requires_grad())
    hv = hv + flat_grad((grad_penalty_ * v.detach()).sum(), params_, false, /*retain_graph=*/true);
  return hv;
}

namespace {
// Splits the trainable parameters into those the policy distribution depends on and the rest.
void split_params(GaussianPolicy& policy, const torch::Tensor& obs,
                  std::vector<torch::Tensor>& dist_params, std::vector<torch::Tensor>& others) {
  const auto params = policy->trainable_parameters();
  const GaussianDist d = policy->dist(obs.narrow(0, 0, 1));
  const torch::Tensor probe = d.mean.sum() + d.log_std.sum();
  const auto grads = torch::autograd::grad({probe}, params, {}, false, false, true);
  for (std::size_t i = 0; i < params.size(); ++i)
    (grads[i].defined() ? dist_params : others).push_back(params[i]);
}
}  // namespace

UpdateStats Npo::update(GaussianPolicy& policy, const UpdateData& data) {
  std::vector<torch::Tensor> params, reference;
  split_params(policy, data.obs, params, reference);
  const double delta = cfg_.step_size;
  const Shard& shard = data.shard;  // sums over the ranks (identities in one process)

  const torch::Tensor loss_before_t =
      surrogate_loss(policy, policy->dist(data.obs), data, cfg_);
  const double loss_before = shard.total(loss_before_t.item<double>());
  const torch::Tensor g = shard.total(flat_grad(loss_before_t, params));

  // Fisher-vector products on every k-th sample of the batch (a known speed-up,
  // docs/algorithms.md).
  torch::Tensor fvp_obs = data.obs;
  GaussianDist fvp_old = data.old_dist;
  int64_t fvp_rows = shard.global_rows;
  if (cfg_.fvp_subsample > 1) {
    const torch::Tensor idx =
        shard.distributed() ? shard.every_kth(cfg_.fvp_subsample, &fvp_rows)
                            : torch::arange(0, data.obs.size(0), cfg_.fvp_subsample);
    fvp_obs = data.obs.index_select(0, idx);
    fvp_old = data.old_dist.rows(idx);
  }
  const FisherVectorProduct Hv(policy, fvp_obs, fvp_old, params, cfg_.cg_damping, shard, fvp_rows,
                               policy->regularizer());
  const torch::Tensor x = conjugate_gradient(Hv, g, cfg_.cg_iters);
  const double xHx = x.dot(Hv(x)).item<double>();
  const double initial_step = std::sqrt(2.0 * delta / (xHx + 1e-8));
  const torch::Tensor full_step = initial_step * x;

  const torch::Tensor theta0 = get_flat_params(params);
  double loss_after = loss_before, kl_after = 0.0;
  int backtracks = 0;
  bool accepted = false;
  {
    torch::NoGradGuard no_grad;
    for (int k = 0; k < cfg_.max_backtracks; ++k) {
      backtracks = k;
      set_flat_params(params, theta0 - std::pow(cfg_.backtrack_ratio, k) * full_step);
      const GaussianDist d = policy->dist(data.obs);
      loss_after = shard.total(surrogate_loss(policy, d, data, cfg_).item<double>());
      kl_after = shard.total(mean_kl(data.old_dist, d, shard).item<double>());
      if (std::isfinite(loss_after) && std::isfinite(kl_after) && loss_after < loss_before &&
          kl_after <= delta) {
        accepted = true;
        break;
      }
    }
    const bool finite = std::isfinite(loss_after) && std::isfinite(kl_after);
    if (!accepted && (!cfg_.accept_violation || !finite)) {
      set_flat_params(params, theta0);
      loss_after = loss_before;
      kl_after = 0.0;
    }
  }

  // Reference parameters: the exact minimiser of the quadratic penalty (see npo.hpp).
  if (!reference.empty()) {
    const torch::Tensor reg = policy->regularizer();
    const torch::Tensor gr = flat_grad(reg, reference);
    const double alpha = policy->config().mwr_alpha;
    const double n = static_cast<double>(policy->spec().act_size());
    if (alpha > 0)
      set_flat_params(reference, get_flat_params(reference) - gr / (alpha * n));
  }

  return {{"LossBefore", loss_before},
          {"LossAfter", loss_after},
          {"MeanKL", kl_after},
          {"dLoss", loss_before - loss_after},
          {"Backtracks", static_cast<double>(backtracks)},
          {"StepAccepted", accepted ? 1.0 : 0.0},
          {"InitialStepSize", initial_step}};
}

}  // namespace lwrl
