#include "algos/algo_config.hpp"

#include <algorithm>

#include "core/log.hpp"

namespace lwrl {

namespace {

// One table per algorithm: each key it reads, once, with how it is read (range checks
// included); the foreign-key check and the reading both use these tables.
struct Key {
  const char* name;
  void (*read)(const Config& c, const char* key, AlgoConfig& a);
};
using Keys = std::vector<Key>;

// Read by every algorithm.
const Keys kCommon = {
    {"discount", [](const Config& c, const char* k,
                    AlgoConfig& a) { a.discount = c.get(k, a.discount, between(0, 1)); }},
    {"gae_lambda", [](const Config& c, const char* k,
                      AlgoConfig& a) { a.gae_lambda = c.get(k, a.gae_lambda, between(0, 1)); }},
    {"center_advantages",
     [](const Config& c, const char* k, AlgoConfig& a) {
       a.center_advantages = c.get(k, a.center_advantages);
     }},
    {"entropy_coef",
     [](const Config& c, const char* k, AlgoConfig& a) {
       a.entropy_coef = c.get(k, a.entropy_coef, non_negative());
     }},
    {"mean_bound_coef",
     [](const Config& c, const char* k, AlgoConfig& a) {
       a.mean_bound_coef = c.get(k, a.mean_bound_coef, non_negative());
     }},
    {"mean_bound", [](const Config& c, const char* k,
                      AlgoConfig& a) { a.mean_bound = c.get(k, a.mean_bound, positive()); }},
    {"noise_correlation",
     [](const Config& c, const char* k, AlgoConfig& a) {
       a.noise_correlation = c.get(k, a.noise_correlation, Range{0, 1, false, true});
     }},
};
// TRPO and TNPG (natural policy optimisation).
const Keys kNpo = {
    {"step_size", [](const Config& c, const char* k,
                     AlgoConfig& a) { a.step_size = c.get(k, a.step_size, positive()); }},
    {"cg_iters", [](const Config& c, const char* k,
                    AlgoConfig& a) { a.cg_iters = c.get(k, a.cg_iters, at_least(1)); }},
    {"cg_damping", [](const Config& c, const char* k,
                      AlgoConfig& a) { a.cg_damping = c.get(k, a.cg_damping, non_negative()); }},
    {"backtrack_ratio",
     [](const Config& c, const char* k, AlgoConfig& a) {
       a.backtrack_ratio = c.get(k, a.backtrack_ratio, Range{0, 1, true, true});
     }},
    {"max_backtracks",
     [](const Config& c, const char* k, AlgoConfig& a) {
       a.max_backtracks = c.get(k, a.max_backtracks, at_least(1));
     }},
    {"accept_violation", [](const Config& c, const char* k,
                            AlgoConfig& a) { a.accept_violation = c.get(k, a.accept_violation); }},
    {"fvp_subsample",
     [](const Config& c, const char* k, AlgoConfig& a) {
       a.fvp_subsample = c.get(k, a.fvp_subsample, at_least(1));
     }},
};
const Keys kVpg = {
    {"learning_rate",
     [](const Config& c, const char* k, AlgoConfig& a) {
       a.learning_rate = c.get(k, a.learning_rate, positive());
     }},
};
const Keys kPpoClip = {
    {"learning_rate",
     [](const Config& c, const char* k, AlgoConfig& a) {
       a.learning_rate = c.get(k, a.learning_rate, positive());
     }},
    {"epochs", [](const Config& c, const char* k,
                  AlgoConfig& a) { a.epochs = c.get(k, a.epochs, at_least(1)); }},
    {"minibatches", [](const Config& c, const char* k,
                       AlgoConfig& a) { a.minibatches = c.get(k, a.minibatches, at_least(1)); }},
    {"clip_range", [](const Config& c, const char* k,
                      AlgoConfig& a) { a.clip_range = c.get(k, a.clip_range, positive()); }},
    {"max_grad_norm",
     [](const Config& c, const char* k, AlgoConfig& a) {
       a.max_grad_norm = c.get(k, a.max_grad_norm, non_negative());
     }},
    {"target_kl", [](const Config& c, const char* k,
                     AlgoConfig& a) { a.target_kl = c.get(k, a.target_kl, non_negative()); }},
    {"normalize_minibatch_advantages",
     [](const Config& c, const char* k, AlgoConfig& a) {
       a.normalize_minibatch_advantages = c.get(k, a.normalize_minibatch_advantages);
     }},
    {"ratio",
     [](const Config& c, const char* k, AlgoConfig& a) {
       a.per_action_ratio = c.choice(k, "joint", {"joint", "per_action"}) == "per_action";
     }},
};
const Keys kPpoPenalty = {
    {"step_size", [](const Config& c, const char* k,
                     AlgoConfig& a) { a.step_size = c.get(k, a.step_size, positive()); }},
    {"initial_penalty",
     [](const Config& c, const char* k, AlgoConfig& a) {
       a.initial_penalty = c.get(k, a.initial_penalty, positive());
     }},
    {"min_penalty", [](const Config& c, const char* k,
                       AlgoConfig& a) { a.min_penalty = c.get(k, a.min_penalty, positive()); }},
    {"max_penalty", [](const Config& c, const char* k,
                       AlgoConfig& a) { a.max_penalty = c.get(k, a.max_penalty, positive()); }},
    {"lbfgs_iters", [](const Config& c, const char* k,
                       AlgoConfig& a) { a.lbfgs_iters = c.get(k, a.lbfgs_iters, at_least(1)); }},
    {"max_penalty_itr",
     [](const Config& c, const char* k, AlgoConfig& a) {
       a.max_penalty_itr = c.get(k, a.max_penalty_itr, at_least(1));
     }},
};

const char* const kNames[] = {"vpg", "tnpg", "trpo", "ppo_penalty", "ppo_clip"};

const Keys& keys_of(const std::string& name) {
  if (name == "trpo" || name == "tnpg") return kNpo;
  if (name == "vpg") return kVpg;
  if (name == "ppo_clip") return kPpoClip;
  return kPpoPenalty;
}

bool contains(const Keys& keys, const std::string& k) {
  return std::any_of(keys.begin(), keys.end(), [&](const Key& x) { return k == x.name; });
}

// A key of another algorithm is an error naming the algorithms that use it, or, when the
// algorithm was switched with --set algo.name=..., a warning (the file's settings for the
// algorithm it named are ignored).
void reject_foreign_keys(const Config& c, const std::string& name) {
  const Keys& mine = keys_of(name);
  for (const std::string& k : c.keys()) {
    if (k == "name" || contains(kCommon, k) || contains(mine, k)) continue;
    std::string users;
    for (const char* other : kNames)
      if (contains(keys_of(other), k)) users += std::string(users.empty() ? "" : ", ") + other;
    if (users.empty()) continue;  // an unknown key: Config::finish reports it
    if (c.overridden("name")) {
      log().warn("{}: {}.{} is a setting of {}, ignored: --set {}.name={}", c.file(), c.path(), k,
                 users, c.path(), name);
      c.ignore(k);
      continue;
    }
    std::string list;
    for (const Key& m : mine) list += std::string(list.empty() ? "" : ", ") + m.name;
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
  if (a.name == "ppo_clip") {
    a.learning_rate = 3e-4;
    a.gae_lambda = 0.95;
  }
  // Only the chosen algorithm's keys are read, so the resolved config.yaml lists just those.
  for (const Key& k : kCommon) k.read(c, k.name, a);
  for (const Key& k : keys_of(a.name)) k.read(c, k.name, a);
  if (a.name == "ppo_penalty" && a.min_penalty > a.max_penalty)
    c.fail("min_penalty", "must not exceed max_penalty");
  return a;
}

}  // namespace lwrl
