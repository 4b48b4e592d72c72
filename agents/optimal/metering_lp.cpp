// Optimal ramp metering as a linear program (metering_lp.hpp): the problem is validated
// (metering_lp_validate.cpp), the LP built over cell groups and their segments
// (metering_lp_groups.cpp, metering_lp_build.cpp), solved with COIN-OR CLP in a child process
// (or taken from the cache: lp_cache.hpp), warm-started from an earlier basis when given
// (metering_lp_warm.cpp), and the plan read off the solution (metering_lp_extract.cpp).
#include "agents/optimal/metering_lp.hpp"

#include <chrono>
#include <string>

#include "agents/optimal/lp_cache.hpp"
#include "agents/optimal/metering_lp_detail.hpp"
#include "envs/scenario/free_flow_splits.hpp"
#include "envs/scenario/merged_lanes.hpp"

namespace lwrl {

MeteringPlan plan_optimal_metering(const MeteringProblem& p, const MeteringLpOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  // Unknown split ratios (solved by the CTM every step) at their free-flow values, HOV lanes
  // merged into the mainline: the LP needs fixed ratios and one lane group
  // (envs/scenario/free_flow_splits.hpp, merged_lanes.hpp).
  const Scenario s = with_free_flow_splits(with_hov_merged(p.scenario));
  metering_lp::validate(p, o, s);
  const metering_lp::BuiltLp b = metering_lp::build(p, o, s);
  const double build_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  LpSolveOptions solver = o.solver;
  if (o.warm_start) solver.start_basis = metering_lp::shifted_basis(*o.warm_start, b.lp, o.warm_shift_steps);
  const LpSolution sol = solve_lp_cached(
      b.lp, o.what.empty() ? "optimal metering LP (scenario '" + s.name + "')" : o.what, solver);
  MeteringPlan plan = metering_lp::extract(p, b, sol);
  plan.build_s = build_s;
  plan.warm = !solver.start_basis.empty();
  if (!sol.basis.empty()) plan.basis = {sol.basis, b.lp.col_key, b.lp.row_key};
  return plan;
}

}  // namespace lwrl
