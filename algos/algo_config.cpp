#include "algos/algo_config.hpp"

namespace lwrl {

AlgoConfig AlgoConfig::read(const Config& c) {
  AlgoConfig a;
  a.name = c.choice("name", a.name, {"vpg", "tnpg", "trpo", "ppo_penalty", "ppo_clip"});
  // Algorithm-specific defaults, before reading the overrides.
  if (a.name == "tnpg") { a.max_backtracks = 1; a.accept_violation = true; }
  if (a.name == "ppo_clip") { a.learning_rate = 3e-4; a.gae_lambda = 0.95; }
  a.discount = c.get("discount", a.discount, between(0, 1));
  a.gae_lambda = c.get("gae_lambda", a.gae_lambda, between(0, 1));
  a.center_advantages = c.get("center_advantages", a.center_advantages);
  a.entropy_coef = c.get("entropy_coef", a.entropy_coef, non_negative());
  // Every key is read whatever the algorithm (one set of settings, CleanRL style), so that
  // --set algo.name=... switches algorithms without editing the file.
  // the KL bound (NPO and KL-penalty PPO), then NPO's conjugate gradient and line search
  a.step_size = c.get("step_size", a.step_size, positive());
  a.cg_iters = c.get("cg_iters", a.cg_iters, at_least(1));
  a.cg_damping = c.get("cg_damping", a.cg_damping, non_negative());
  a.backtrack_ratio = c.get("backtrack_ratio", a.backtrack_ratio, Range{0, 1, true, true});
  a.max_backtracks = c.get("max_backtracks", a.max_backtracks, at_least(1));
  a.accept_violation = c.get("accept_violation", a.accept_violation);
  a.fvp_subsample = c.get("fvp_subsample", a.fvp_subsample, at_least(1));
  // VPG and clipped PPO
  a.learning_rate = c.get("learning_rate", a.learning_rate, positive());
  a.epochs = c.get("epochs", a.epochs, at_least(1));
  a.minibatches = c.get("minibatches", a.minibatches, at_least(1));
  a.clip_range = c.get("clip_range", a.clip_range, positive());
  a.max_grad_norm = c.get("max_grad_norm", a.max_grad_norm, non_negative());
  a.target_kl = c.get("target_kl", a.target_kl, non_negative());
  a.normalize_minibatch_advantages =
      c.get("normalize_minibatch_advantages", a.normalize_minibatch_advantages);
  // KL-penalty PPO
  a.initial_penalty = c.get("initial_penalty", a.initial_penalty, positive());
  a.min_penalty = c.get("min_penalty", a.min_penalty, positive());
  a.max_penalty = c.get("max_penalty", a.max_penalty, positive());
  a.lbfgs_iters = c.get("lbfgs_iters", a.lbfgs_iters, at_least(1));
  a.max_penalty_itr = c.get("max_penalty_itr", a.max_penalty_itr, at_least(1));
  if (a.min_penalty > a.max_penalty) c.fail("min_penalty", "must not exceed max_penalty");
  return a;
}

}  // namespace lwrl
