// The plan read off a solution of the metering LP: the LP trajectory's vehicle-hours and exits,
// and the rate of every metered ramp in every decision for the replay on envs/ctm.
#include <algorithm>
#include <vector>

#include "agents/optimal/metering_lp_detail.hpp"

namespace lwrl::metering_lp {

MeteringPlan extract(const MeteringProblem& p, const BuiltLp& b, const LpSolution& sol) {
  const LinearProgram& lp = b.lp;
  const std::vector<LpCellGroup>& G = b.G;
  const std::size_t NG = G.size(), J = b.ramp_group.size(), A = p.metered.size();
  const int K = b.K, D = b.D, per_decision = b.per_decision;
  const double h = b.h;
  const auto &n = b.n, &q = b.q, &f_col = b.f_col, &r_col = b.r_col;
  const auto &Q = b.Q, &u_col = b.u_col;
  const auto &bbar_k = b.bbar_k, &alpha_k = b.alpha_k;
  const auto &segments = b.segments;
  const auto &seg_row_k = b.seg_row_k, &seg_recv_k = b.seg_recv_k;
  const auto &action_of = b.action_of, &segment_of_ramp = b.segment_of_ramp;
  MeteringPlan plan;
  plan.lp_dt_s = b.dt;
  plan.groups = static_cast<int>(NG);
  plan.steps = K;
  plan.rows = lp.num_rows();
  plan.cols = lp.num_cols();
  plan.solve_s = sol.seconds;
  plan.iterations = sol.iterations;
  plan.lp_objective = sol.objective;
  for (int k = 0; k < K; ++k) {
    double veh = sol.x[Q[k]], queued = sol.x[Q[k]];
    for (std::size_t g = 0; g < NG; ++g) veh += sol.x[n[k][g]];
    for (std::size_t j = 0; j < J; ++j) {
      veh += sol.x[q[k][j]];
      queued += sol.x[q[k][j]];
    }
    plan.lp_vht += veh * h;
    plan.lp_vht_queue += queued * h;
    for (std::size_t g = 0; g < NG; ++g) {
      const double out = sol.x[f_col[k][g]];
      plan.exited_offramp_veh += (1 - bbar_k[k][g]) * out;
      if (g + 1 == NG) plan.exited_end_veh += bbar_k[k][g] * out;
    }
  }
  // The replayed rate of a decision: the largest rate any of its LP steps needs. Where the
  // merge is free that is the LP's ramp flow; where the merge is full and the LP holds the
  // mainline below its sending S (flow f), envs/ctm's proportional node model gives each input
  // its demand x supply / total demand, so the ramp must demand r S / f to receive r.
  plan.rate_vph.assign(D, std::vector<double>(A, 0.0));
  std::vector<double> inflow(NG), sending(NG), upstream(NG);
  for (int k = 0; k < K; ++k) {
    const int d = k / per_decision;
    for (std::size_t g = 0; g < NG; ++g) {
      if (g == 0) {
        upstream[g] = sol.x[u_col[k]];
        sending[g] = sol.x[Q[k]] + b.d_up[k];
      } else {
        upstream[g] = sol.x[f_col[k][g - 1]];
        sending[g] = std::min(alpha_k[k][g - 1] * sol.x[n[k][g - 1]], G[g - 1].capacity_veh);
      }
      inflow[g] = (g == 0 ? 1.0 : bbar_k[k][g - 1]) * upstream[g];
    }
    for (std::size_t j = 0; j < J; ++j) inflow[b.ramp_group[j]] += sol.x[r_col[k][j]];
    auto full = [](double flow, double cap) { return flow >= cap - 1e-6 * std::max(1.0, cap); };
    for (std::size_t j = 0; j < J; ++j) {
      const int a = action_of[j];
      if (a < 0) continue;
      const std::size_t g = static_cast<std::size_t>(b.ramp_group[j]);
      // Full: the ramp's segment receives all it can, or is at its capacity.
      auto flow = [&](const RowRef& row) {
        double v = 0;
        for (std::size_t e = row.first; e < row.end; ++e)
          v += lp.entry_value[e] * sol.x[lp.entry_col[e]];
        return v;
      };
      const int sg = segment_of_ramp[j];
      const RowRef &cap = seg_row_k[k][sg], &recv = seg_recv_k[k][sg];
      const bool merge_full =
          full(flow(recv), recv.hi - segments[sg].w_frac * sol.x[n[k][g]]) || full(flow(cap), cap.hi);
      double rate = sol.x[r_col[k][j]] / h;
      if (merge_full && upstream[g] < sending[g])
        rate = upstream[g] > 0 ? rate * sending[g] / upstream[g] : p.r_max_vph[a];
      plan.rate_vph[d][a] = std::max(plan.rate_vph[d][a], rate);
    }
  }
  for (auto& row : plan.rate_vph)
    for (std::size_t a = 0; a < A; ++a)
      row[a] = std::clamp(row[a], p.r_min_vph[a], p.r_max_vph[a]);
  return plan;
}

}  // namespace lwrl::metering_lp
