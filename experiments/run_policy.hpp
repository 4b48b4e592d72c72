#pragma once
// A trained run as a controller of an experiment's evaluation env. When the run was trained
// on the same layout (observation shape, controlled cells, action box) its exported policy.pt
// runs as it is; on another corridor the run's checkpoint is transferred
// (agents/policies/transfer.hpp), with the target's per-cell observation statistics taken
// from one unmetered (NoRM) day of the target's training env.
#include <memory>
#include <string>

#include "core/controller.hpp"
#include "core/running_mean_std.hpp"
#include "experiments/experiment.hpp"

namespace lwrl {

// `label` names the controller ("" : the run's experiment name).
std::unique_ptr<Controller> load_run_controller(const std::string& run_dir,
                                                const Experiment& target,
                                                const std::string& label);

// Per-cell observation statistics of `factory`'s env over one NoRM day with `seed`.
RunningMeanStd norm_day_obs_stats(const EnvFactory& factory, uint64_t seed);

}  // namespace lwrl
