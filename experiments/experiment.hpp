#pragma once
// An experiment file (experiments/<paper experiment>/<variant>.yaml) turned into validated,
// typed settings: env, policy, baseline, algorithm, training budget and evaluation. Every error
// names file:line and key; unknown keys are rejected; the resolved configuration (every default
// written out) goes to the run directory as config.yaml.
#include <cstdint>
#include <string>
#include <vector>

#include "agents/policies/baseline.hpp"
#include "agents/policies/policy_config.hpp"
#include "algos/algo_config.hpp"
#include "core/config.hpp"
#include "core/env.hpp"

namespace lwrl {

struct TrainConfig {
  int iterations = 100;
  int batch_size = 4000;    // env steps per iteration (rounded up to whole episodes per env)
  int num_envs = 4;         // envs stepped together (VecEnv)
  int env_threads = 2;      // threads stepping them
  int torch_threads = 1;    // intra-op threads of LibTorch (1: parallelise over envs instead)
  // Ranks of one process (threads, each with its share of the envs and of the update) when
  // not started by an MPI launcher; "auto" in the file: the cores, lowered to a divisor of
  // num_envs. Under MPI the launcher's ranks are used instead.
  int ranks = 1;
  // A corridor-set run (e.g. models/generalist) whose weights start the policy (fine-tuning;
  // experiments/generalist.hpp); empty: fresh weights. A relative path is taken from the
  // experiment file's folder (lwrl train --init makes it absolute first).
  std::string init;
  // Only with init: true restarts the policy's exploration at policy.init_log_std (the
  // log-std's bias at it, its state-dependent weights at zero) instead of keeping the run's,
  // which its training has narrowed.
  bool init_reset_log_std = false;
  int checkpoint_every = 1; // iterations between checkpoints
  // Every snapshot_every iterations (0: never), a copy of the run as it is then:
  // snapshots/<iteration>/ with config.yaml and checkpoint.pt, a run directory of its own
  // (lwrl compare --run, lwrl eval), e.g. for the learning curve on a corridor left out.
  int snapshot_every = 0;
  int eval_every = 5;       // iterations between deterministic evaluation episodes (0: never)
  bool log_timings = true;  // false: wall-clock columns left empty, progress.csv byte-identical
  static TrainConfig read(const Config& c);
};

struct EvalConfig {
  int episodes = 5;                       // deterministic evaluation episodes, seeds below
  uint64_t seed = 1000000;                // evaluation seeds: seed, seed + 1, ...
  std::vector<std::string> controllers;   // expert baselines to compare with (norm, alinea, fixed)
  // Overrides of env keys for evaluation only, e.g. ["demand_noise=0.02"]: train on the
  // deterministic day, evaluate over K noisy days.
  std::vector<std::string> env_set;
  Config section;                         // eval: section; eval.<controller>: its options
  static EvalConfig read(const Config& c, const std::string& env_type);
};

struct Experiment {
  std::string file, dir, name, env_type;
  uint64_t seed = 0;
  Config root;            // the whole document (env section kept for factories)
  EnvFactory env_factory;       // training env
  EnvFactory eval_env_factory;  // evaluation env (env_factory with eval.env_set applied)
  PolicyConfig policy;
  BaselineConfig baseline;
  AlgoConfig algo;
  TrainConfig train;
  EvalConfig eval;

  // Loads and validates `path` with --set overrides; `seed` (when >= 0) replaces the file's.
  static Experiment load(const std::string& path, const std::vector<std::string>& overrides = {},
                         int64_t seed = -1);
  std::string resolved_yaml() const { return root.resolved_yaml(); }
  // Steps per env per iteration: whole episodes covering at least batch_size steps.
  int steps_per_env(int horizon) const;
};

}  // namespace lwrl
