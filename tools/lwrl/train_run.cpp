#include "tools/lwrl/train_run.hpp"

#include <atomic>
#include <csignal>
#include <filesystem>

#include "agents/policies/export.hpp"
#include "core/dist/thread_world.hpp"
#include "core/log.hpp"
#include "tools/lwrl/progress_bar.hpp"

namespace lwrl::cli {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }

// One rank's part (every rank of `comm` calls it).
bool train_rank(const Experiment& exp, const RunDir& run, bool resume, dist::Communicator& comm,
                const std::string& ranks_are, std::unique_ptr<Trainer>* trained,
                const std::function<void()>& started) {
  const bool root = comm.is_root();
  if (root) {
    std::filesystem::create_directories(run.path);
    log_to_file(run.log());
    log().info("training {} ({}, {} on {}) seed {} -> {}{}", exp.name, exp.file, exp.algo.name,
               exp.env_type, exp.seed, run.path,
               comm.distributed() ? " on " + std::to_string(comm.size()) + " " + ranks_are : "");
    if (started) started();
  }
  if (comm.distributed()) comm.barrier();  // nobody logs while rank 0 adds the log file
  auto trainer = std::make_unique<Trainer>(exp, run, resume, comm);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::unique_ptr<ProgressBar> bar;
  if (root) bar = std::make_unique<ProgressBar>(trainer->iteration(), exp.train.iterations);
  const bool finished =
      trainer->run(&g_stop, [&](const ProgressRow& r) { if (bar) bar->update(r); });
  if (bar) bar->finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!finished) {
    if (root)
      log().warn("interrupted at iteration {}: checkpoint written to {}; continue with --resume",
                 trainer->iteration(), run.checkpoint());
    return false;
  }
  if (root) {
    export_policy(trainer->policy(), run.policy());
    log().info("wrote {}", run.policy());
  }
  if (trained) *trained = std::move(trainer);
  return true;
}

}  // namespace

bool train_run(const Experiment& exp, const RunDir& run, bool resume, dist::Communicator& comm,
               std::unique_ptr<Trainer>* trained, const std::function<void()>& started) {
  if (comm.distributed() || exp.train.ranks <= 1)
    return train_rank(exp, run, resume, comm, "MPI ranks", trained, started);
  // train.ranks threads of this process, side by side: the collectives of MPI ranks, so the
  // numbers are those of `mpirun -np R` (docs/architecture.md).
  bool finished = false;
  dist::ThreadWorld::run(
      exp.train.ranks,
      [&](dist::Communicator& rank_comm) {
        std::unique_ptr<Trainer> mine;
        const bool done =
            train_rank(exp, run, resume, rank_comm, "rank threads", &mine, started);
        if (rank_comm.is_root()) {
          finished = done;
          if (trained) *trained = std::move(mine);
        }
      },
      dist::ThreadWorld::Schedule::concurrent);
  return finished;
}

}  // namespace lwrl::cli
