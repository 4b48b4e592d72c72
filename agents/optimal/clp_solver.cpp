// solve_lp with COIN-OR CLP (ClpSimplex): load the column-ordered matrix, presolve, simplex or
// barrier, and a clear error for every status but "proven optimal".
#include <ClpSimplex.hpp>
#include <ClpSolve.hpp>
#include <CoinPackedMatrix.hpp>

#include <chrono>
#include <cmath>

#include "agents/optimal/linear_program.hpp"
#include "core/error.hpp"

namespace lwrl {
namespace {

// CLP's infinity is COIN_DBL_MAX.
std::vector<double> clp_bounds(const std::vector<double>& v) {
  std::vector<double> out(v);
  for (double& x : out)
    if (std::isinf(x)) x = x > 0 ? COIN_DBL_MAX : -COIN_DBL_MAX;
  return out;
}

}  // namespace

LpSolution solve_lp(const LinearProgram& lp, const std::string& what,
                    const LpSolveOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  CoinPackedMatrix matrix(/*colordered=*/true, lp.entry_row.data(), lp.entry_col.data(),
                          lp.entry_value.data(), static_cast<CoinBigIndex>(lp.num_entries()));
  // Empty trailing rows or columns are not in the triplets: size the matrix explicitly.
  matrix.setDimensions(static_cast<int>(lp.num_rows()), static_cast<int>(lp.num_cols()));
  ClpSimplex model;
  model.setLogLevel(options.log_level);
  const auto col_lo = clp_bounds(lp.col_lo), col_hi = clp_bounds(lp.col_hi);
  const auto row_lo = clp_bounds(lp.row_lo), row_hi = clp_bounds(lp.row_hi);
  model.loadProblem(matrix, col_lo.data(), col_hi.data(), lp.cost.data(), row_lo.data(),
                    row_hi.data());
  ClpSolve solve;
  if (options.method == "dual") solve.setSolveType(ClpSolve::useDual);
  else if (options.method == "primal") solve.setSolveType(ClpSolve::usePrimal);
  else if (options.method == "barrier") solve.setSolveType(ClpSolve::useBarrier);
  else
    throw InputError(what + ": LP method must be dual, primal or barrier, got '" +
                     options.method + "'");
  solve.setPresolveType(ClpSolve::presolveOn);
  // No SIGINT handler of CLP's: it would replace lwrl's (Ctrl-C writes a checkpoint) while the
  // Optimal row's LP is solved beside training (ClpSolve special option 2: interrupt handling).
  solve.setSpecialOption(2, 1);
  model.initialSolve(solve);
  if (model.isProvenPrimalInfeasible())
    throw InputError(what + ": the linear program is infeasible (no plan keeps every constraint, "
                            "e.g. a ramp queue limit that even the maximum rate cannot hold)");
  if (model.isProvenDualInfeasible())
    throw InputError(what + ": the linear program is unbounded");
  if (!model.isProvenOptimal())
    throw InputError(what + ": the LP solver stopped without an optimum (CLP status " +
                     std::to_string(model.status()) + ", secondary " +
                     std::to_string(model.secondaryStatus()) + ")");
  LpSolution s;
  const double* x = model.getColSolution();
  s.x.assign(x, x + lp.num_cols());
  s.objective = model.objectiveValue();
  s.iterations = model.numberIterations();
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace lwrl
