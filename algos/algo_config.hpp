#pragma once
// Every algorithm setting with its default in one place (the experiment's `algo:` section).
// Only the keys of the chosen algorithm are read; a key of another algorithm is an error.
// Defaults are those of the reference implementations (docs/algorithms.md): rllab/garage for
// VPG, TRPO, TNPG and the KL-penalty PPO; Stable-Baselines3/CleanRL for the clipped PPO.
#include <string>

#include "core/config.hpp"

namespace lwrl {

struct AlgoConfig {
  std::string name = "trpo";  // vpg | tnpg | trpo | ppo_penalty | ppo_clip
  // Advantages: GAE(discount, gae_lambda), centred (A - mean) / (std + 1e-8).
  double discount = 0.99;
  double gae_lambda = 0.97;
  bool center_advantages = true;
  double entropy_coef = 0.0;       // bonus added to every surrogate
  // Penalty c_B mean(max(0, |mu| - b)^2) on policy-space means beyond b (0: off).
  double mean_bound_coef = 0.0, mean_bound = 1.0;
  // Exploration noise correlated in time within an episode, AR(1) per action element:
  // eps_t = rho eps_{t-1} + sqrt(1 - rho^2) xi_t, xi_t ~ N(0, 1), eps_0 = xi_0, so that every
  // step's action is still N(mean, sigma^2) (the log-probabilities are unchanged) while a
  // deviation lasts about 1 / (1 - rho) decisions (correlated action noise for PPO: Hollenstein,
  // Martius and Piater, arXiv:2312.11091, 2023). 0: independent draws.
  double noise_correlation = 0.0;
  // NPO family (TRPO, TNPG): mean KL(old || new) <= step_size.
  double step_size = 0.01;
  int cg_iters = 10;
  double cg_damping = 1e-5;        // H + damping I
  double backtrack_ratio = 0.8;
  int max_backtracks = 15;         // TNPG: 1 (garage)
  bool accept_violation = false;   // true: keep a finite last step even if it fails the search
  int fvp_subsample = 1;           // Fisher-vector products on every k-th sample
  // First-order methods (VPG, PPO-clip): Adam.
  double learning_rate = 1e-3;     // PPO-clip: 3e-4
  // PPO-clip
  int epochs = 10;
  int minibatches = 32;
  double clip_range = 0.2;
  // ratio: per_action clips the ratio of each action element (each ramp, an agent) on its own
  // and averages the clipped objectives, as multi-agent PPO does; joint clips pi / pi_old.
  bool per_action_ratio = false;
  double max_grad_norm = 0.5;
  double target_kl = 0.0;          // > 0: stop the epochs once KL > 1.5 target_kl
  bool normalize_minibatch_advantages = true;
  // PPO-penalty (rllab): minimise surrogate + beta KL by L-BFGS, adapting beta.
  double initial_penalty = 1.0, min_penalty = 1e-2, max_penalty = 1e6;
  int lbfgs_iters = 20;
  int max_penalty_itr = 10;

  static AlgoConfig read(const Config& section);
};

}  // namespace lwrl
