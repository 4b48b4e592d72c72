#pragma once
// The training loop (docs/architecture.md, "One training iteration"):
//   {Sampler collects a batch (recording pi_old) -> advantages (GAE, baseline refit) ->
//    algorithm update -> normaliser update -> progress.csv row -> checkpoint}
// A NaN or Inf in the batch, the losses or the parameters stops the run with a message naming
// what; the last good checkpoint stays on disk. Resuming restores policy, baseline, optimiser,
// generator and iteration: it continues exactly as an uninterrupted run.
// Distributed (docs/architecture.md): with R ranks, each rank steps num_envs / R env slots
// with its own episode seeds; rank 0's state (fresh or resumed) is broadcast at the start,
// every reduction of the update spans all ranks so that their parameters stay bit-identical,
// and only rank 0 writes the run directory.
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "agents/policies/baseline.hpp"
#include "agents/policies/gaussian_policy.hpp"
#include "algos/algorithm.hpp"
#include "algos/sampler.hpp"
#include "core/csv.hpp"
#include "core/checkpoint.hpp"
#include "core/dist/communicator.hpp"
#include "core/vec_env.hpp"
#include "experiments/experiment.hpp"
#include "experiments/run_dir.hpp"

namespace lwrl {

// Thrown when training meets a non-finite value; the message says what and where.
class TrainingDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using ProgressRow = std::map<std::string, double>;

class Trainer {
 public:
  Trainer(const Experiment& exp, RunDir run, bool resume,
          dist::Communicator& comm = dist::local());
  // Runs the remaining iterations; returns false when `stop` was raised (a checkpoint is
  // written first). `on_iteration` sees each progress row (for the progress bar).
  bool run(const std::atomic<bool>* stop = nullptr,
           const std::function<void(const ProgressRow&)>& on_iteration = {});
  void save_checkpoint() const;
  // snapshots/<iteration>/ (train.snapshot_every); copies checkpoint.pt when it is current.
  void save_snapshot(bool checkpoint_is_current) const;

  GaussianPolicy& policy() { return policy_; }
  const EnvSpec& spec() const { return venv_->spec(); }
  int iteration() const { return next_iteration_; }
  // The batch of the last iteration (this rank's rows), as sampled.
  const Batch& last_batch() const { return last_batch_; }
  static const std::vector<std::string>& progress_columns();

 private:
  ProgressRow iterate();
  Checkpoint state() const;
  void restore(const Checkpoint& c, const std::string& origin);
  void update_normalizer(const torch::Tensor& obs);
  void add_episode_stats(const Batch& batch, ProgressRow& row) const;
  void check_finite(const torch::Tensor& t, const std::string& what) const;
  void check_finite(double v, const std::string& what) const;

  const Experiment& exp_;
  RunDir run_;
  dist::Communicator* comm_;
  int first_slot_ = 0;  // this rank's env slots: [first_slot_, first_slot_ + venv_->num_envs())
  std::unique_ptr<VecEnv> venv_;
  std::unique_ptr<Env> eval_env_;  // for the deterministic evaluation episode (eval_every)
  GaussianPolicy policy_{nullptr};
  std::unique_ptr<Baseline> baseline_;
  std::unique_ptr<Algorithm> algo_;
  std::unique_ptr<Sampler> sampler_;
  at::Generator gen_;
  Batch last_batch_;
  std::unique_ptr<CsvWriter> progress_;
  int next_iteration_ = 0;
  int64_t env_steps_ = 0;
  double elapsed_s_ = 0.0;
};

}  // namespace lwrl
