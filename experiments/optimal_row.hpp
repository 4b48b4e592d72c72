#pragma once
// The "Optimal" row of the comparison tables on freeway experiments: the metering LP's plan
// (agents/optimal) for the evaluation env's noise-free day, replayed open loop. Available when
// lwrl was built with COIN-OR CLP.
#include <future>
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

// make_optimal_controller on a thread of its own, started early so that the LP solve (about a
// minute on I-210, one core) overlaps the training that comes before the evaluation. The env
// from `make_env` lives here until the plan is done; the destructor waits for the thread.
class OptimalInAdvance {
 public:
  explicit OptimalInAdvance(const EnvFactory& make_env);
  // Waits for the plan and hands the controller over; rethrows what planning threw.
  std::unique_ptr<Controller> take();

 private:
  std::unique_ptr<Env> env_;
  std::future<std::unique_ptr<Controller>> plan_;  // after env_: destroyed (joined) first
};

}  // namespace lwrl
