#pragma once
// The comparison of an experiment's learned controllers with its expert controllers (NoRM,
// ALINEA, fixed) over eval.episodes seeds, written as eval.csv / eval.md plus the time series of
// each controller's first episode (for the plots).
#include <string>
#include <utility>
#include <vector>

#include "core/controller.hpp"
#include "experiments/evaluation.hpp"
#include "experiments/experiment.hpp"
#include "experiments/optimal_row.hpp"

namespace lwrl {

// Paper names: norm -> NoRM, alinea -> ALINEA, fixed -> Fixed.
std::string display_label(const std::string& controller_name);

// Expert controllers first (in eval.controllers order), the Optimal row on freeway
// experiments (unless `with_optimal` is false; from `planned` when given, else planned here),
// then `learned` (label, controller).
std::vector<Evaluation> evaluate_experiment(
    const Experiment& exp, const std::vector<std::pair<std::string, Controller*>>& learned,
    int episodes, bool with_optimal = true, OptimalInAdvance* planned = nullptr);

// Writes <dir>/<stem>.csv, <dir>/<stem>.md and the traces; returns the printed table.
std::string write_report(const std::vector<Evaluation>& evals, const std::string& dir,
                         const std::string& stem);

}  // namespace lwrl
