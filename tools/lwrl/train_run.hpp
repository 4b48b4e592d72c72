#pragma once
// One training run as `lwrl train` and `lwrl sweep` do it: train (SIGINT / SIGTERM write a
// checkpoint and stop), export policy.pt. With a distributed communicator every rank calls it
// and only rank 0 writes.
#include "core/dist/communicator.hpp"
#include "experiments/experiment.hpp"
#include "experiments/run_dir.hpp"
#include "experiments/trainer.hpp"

namespace lwrl::cli {

// False when interrupted (the checkpoint is written; continue with --resume).
bool train_run(const Experiment& exp, const RunDir& run, bool resume, dist::Communicator& comm,
               std::unique_ptr<Trainer>* trained = nullptr);

}  // namespace lwrl::cli
