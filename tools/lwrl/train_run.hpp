#pragma once
// One training run as `lwrl train` and `lwrl sweep` do it: train (SIGINT / SIGTERM write a
// checkpoint and stop), export policy.pt. With a distributed communicator every rank calls it
// and only rank 0 writes.
#include <functional>

#include "core/dist/communicator.hpp"
#include "experiments/experiment.hpp"
#include "experiments/run_dir.hpp"
#include "experiments/trainer.hpp"

namespace lwrl::cli {

// False when interrupted (the checkpoint is written; continue with --resume). `started` is
// called by rank 0 once the run's log file is set, before the first iteration.
bool train_run(const Experiment& exp, const RunDir& run, bool resume, dist::Communicator& comm,
               std::unique_ptr<Trainer>* trained = nullptr,
               const std::function<void()>& started = {});

}  // namespace lwrl::cli
