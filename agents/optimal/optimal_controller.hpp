#pragma once
// The "Optimal" controller: the metering LP's plan for the freeway env's noise-free day
// (perfect foresight of the deterministic demand), replayed open loop: at decision d every
// metered ramp gets the plan's rate for d. On a noisy evaluation day it still replays the plan
// of the mean (noise-free) day.
#include <vector>

#include "agents/optimal/metering_lp.hpp"
#include "core/controller.hpp"

namespace lwrl {

class Freeway;

// The LP problem of a Freeway env: its scenario (demand factors 1), control period, decisions,
// action bounds, and the state after its unmetered warm-up (simulated on envs/ctm).
MeteringProblem metering_problem(const Freeway& env);

class OptimalController : public Controller {
 public:
  // Solves the LP once; InputError if `env` is not a Freeway or the LP fails.
  OptimalController(const Env& env, const MeteringLpOptions& options = {});
  std::string name() const override { return "optimal"; }
  void act(const Env& env, span<const float> obs, span<float> action) override;
  const MeteringPlan& plan() const { return plan_; }

 private:
  MeteringPlan plan_;
  double start_s_, decision_dt_s_;
};

}  // namespace lwrl
