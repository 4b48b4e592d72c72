#include "algos/algo_config.hpp"

#include <algorithm>

#include "core/log.hpp"

namespace lwrl {

namespace {
// The keys each algorithm reads, besides the common ones (name, discount, gae_lambda,
// center_advantages, entropy_coef, mean_bound_coef, mean_bound).
const std::vector<std::string> kNpoKeys = {"step_size",       "cg_iters",       "cg_damping",
                                           "backtrack_ratio", "max_backtracks", "accept_violation",
                                           "fvp_subsample"};
const std::vector<std::string> kVpgKeys = {"learning_rate"};
const std::vector<std::string> kPpoClipKeys = {"learning_rate", "epochs",     "minibatches",
                                               "clip_range",    "max_grad_norm", "target_kl",
                                               "normalize_minibatch_advantages", "ratio"};
const std::vector<std::string> kPpoPenaltyKeys = {"step_size",   "initial_penalty", "min_penalty",
                                                  "max_penalty", "lbfgs_iters",     "max_penalty_itr"};
const std::vector<std::string> kCommonKeys = {"name", "discount", "gae_lambda",
                                              "center_advantages", "entropy_coef",
                                              "mean_bound_coef", "mean_bound"};

const std::vector<std::string>& keys_of(const std::string& name) {
  if (name == "trpo" || name == "tnpg") return kNpoKeys;
  if (name == "vpg") return kVpgKeys;
  if (name == "ppo_clip") return kPpoClipKeys;
  return kPpoPenaltyKeys;
}

bool contains(const std::vector<std::string>& v, const std::string& k) {
  return std::find(v.begin(), v.end(), k) != v.end();
}

// A key of another algorithm is an error naming the algorithms that use it, or, when the
// algorithm was switched with --set algo.name=..., a warning (the file's settings for the
// algorithm it named are ignored).
void reject_foreign_keys(const Config& c, const std::string& name) {
  const auto& mine = keys_of(name);
  for (const std::string& k : c.keys()) {
    if (contains(kCommonKeys, k) || contains(mine, k)) continue;
    std::string users;
    for (const char* other : {"vpg", "tnpg", "trpo", "ppo_penalty", "ppo_clip"})
      if (contains(keys_of(other), k)) users += std::string(users.empty() ? "" : ", ") + other;
    if (users.empty()) continue;  // an unknown key: Config::finish reports it
    if (c.overridden("name")) {
      log().warn("{}: {}.{} is a setting of {}, ignored: --set {}.name={}", c.file(), c.path(),
                 k, users, c.path(), name);
      c.ignore(k);
      continue;
    }
    std::string list;
    for (const auto& m : mine) list += (list.empty() ? "" : ", ") + m;
    c.fail(k, "is a setting of " + users + ", not of " + name + " (the " + name +
                  " settings: " + list + ")");
  }
}
}  // namespace

AlgoConfig AlgoConfig::read(const Config& c) {
  AlgoConfig a;
  a.name = c.choice("name", a.name, {"vpg", "tnpg", "trpo", "ppo_penalty", "ppo_clip"});
  reject_foreign_keys(c, a.name);
  // Algorithm-specific defaults, before reading the overrides. TNPG is garage's: one natural
  // step of KL length step_size, kept only if it improves the surrogate within the bound.
  if (a.name == "tnpg") a.max_backtracks = 1;
  if (a.name == "ppo_clip") { a.learning_rate = 3e-4; a.gae_lambda = 0.95; }
  a.discount = c.get("discount", a.discount, between(0, 1));
  a.gae_lambda = c.get("gae_lambda", a.gae_lambda, between(0, 1));
  a.center_advantages = c.get("center_advantages", a.center_advantages);
  a.entropy_coef = c.get("entropy_coef", a.entropy_coef, non_negative());
  a.mean_bound_coef = c.get("mean_bound_coef", a.mean_bound_coef, non_negative());
  a.mean_bound = c.get("mean_bound", a.mean_bound, positive());
  // Only the chosen algorithm's keys are read, so the resolved config.yaml lists just those.
  if (a.name == "trpo" || a.name == "tnpg") {
    a.step_size = c.get("step_size", a.step_size, positive());
    a.cg_iters = c.get("cg_iters", a.cg_iters, at_least(1));
    a.cg_damping = c.get("cg_damping", a.cg_damping, non_negative());
    a.backtrack_ratio = c.get("backtrack_ratio", a.backtrack_ratio, Range{0, 1, true, true});
    a.max_backtracks = c.get("max_backtracks", a.max_backtracks, at_least(1));
    a.accept_violation = c.get("accept_violation", a.accept_violation);
    a.fvp_subsample = c.get("fvp_subsample", a.fvp_subsample, at_least(1));
  } else if (a.name == "vpg") {
    a.learning_rate = c.get("learning_rate", a.learning_rate, positive());
  } else if (a.name == "ppo_clip") {
    a.learning_rate = c.get("learning_rate", a.learning_rate, positive());
    a.epochs = c.get("epochs", a.epochs, at_least(1));
    a.minibatches = c.get("minibatches", a.minibatches, at_least(1));
    a.clip_range = c.get("clip_range", a.clip_range, positive());
    a.max_grad_norm = c.get("max_grad_norm", a.max_grad_norm, non_negative());
    a.target_kl = c.get("target_kl", a.target_kl, non_negative());
    a.normalize_minibatch_advantages =
        c.get("normalize_minibatch_advantages", a.normalize_minibatch_advantages);
    a.per_action_ratio = c.choice("ratio", "joint", {"joint", "per_action"}) == "per_action";
  } else {  // ppo_penalty
    a.step_size = c.get("step_size", a.step_size, positive());
    a.initial_penalty = c.get("initial_penalty", a.initial_penalty, positive());
    a.min_penalty = c.get("min_penalty", a.min_penalty, positive());
    a.max_penalty = c.get("max_penalty", a.max_penalty, positive());
    a.lbfgs_iters = c.get("lbfgs_iters", a.lbfgs_iters, at_least(1));
    a.max_penalty_itr = c.get("max_penalty_itr", a.max_penalty_itr, at_least(1));
    if (a.min_penalty > a.max_penalty) c.fail("min_penalty", "must not exceed max_penalty");
  }
  return a;
}

}  // namespace lwrl
