#pragma once
// The "Optimal" row of the comparison tables on freeway experiments: the metering LP's plan
// (agents/optimal) for the evaluation env's noise-free day, replayed open loop. Available when
// lwrl was built with COIN-OR CLP.
#include <memory>
#include <string>

#include "core/controller.hpp"
#include "core/env.hpp"

namespace lwrl {

bool optimal_available();
// The table note that explains the row (or why it is missing).
std::string optimal_note();
// InputError when lwrl was built without CLP or the LP fails (infeasible, no metered ramp...).
std::unique_ptr<Controller> make_optimal_controller(const Env& env);

}  // namespace lwrl
