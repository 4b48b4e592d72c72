#include "agents/optimal/metering_lp_check.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace lwrl {

std::vector<RowViolation> unmetered_violations(const MeteringProblem& p, const metering_lp::BuiltLp& b,
                                               Ctm ctm) {
  const LinearProgram& lp = b.lp;
  const std::size_t NG = b.G.size(), J = b.r_col.empty() ? 0 : b.r_col[0].size();
  const int fine = static_cast<int>(std::lround(b.dt / ctm.dt()));
  std::vector<double> x(lp.num_cols(), 0.0);
  auto group_vehicles = [&](std::size_t g) {
    double v = 0;
    for (int c = b.G[g].first_cell; c <= b.G[g].last_cell; ++c) v += ctm.vehicles()[c];
    return v;
  };
  auto take_state = [&](int k) {
    for (std::size_t g = 0; g < NG; ++g) x[b.n[k][g]] = group_vehicles(g);
    for (std::size_t j = 0; j < J; ++j) x[b.q[k][j]] = ctm.queues()[j];
    x[b.Q[k]] = ctm.upstream_queue();
  };
  take_state(0);
  for (int k = 0; k < b.K; ++k) {
    for (int f = 0; f < fine; ++f) {
      ctm.step(p.start_s + k * b.dt + f * ctm.dt(), {});
      for (std::size_t j = 0; j < J; ++j)
        x[b.r_col[k][j]] += ctm.on_ramp_flow_vph()[j] * ctm.dt() / 3600.0;
    }
    take_state(k + 1);
    x[b.u_col[k]] = x[b.Q[k]] + b.d_up[k] - x[b.Q[k + 1]];
    double in = x[b.u_col[k]];
    for (std::size_t g = 0; g < NG; ++g) {
      for (std::size_t j = 0; j < J; ++j)
        if (b.ramp_group[j] == static_cast<int>(g)) in += x[b.r_col[k][j]];
      const double out = x[b.n[k][g]] + in - x[b.n[k + 1][g]];
      x[b.f_col[k][g]] = out;
      in = b.bbar_k[k][g] * out;
    }
  }
  // Row activities A x (the congestion-penalty columns stay 0: their rows are skipped below).
  std::vector<double> act(lp.num_rows(), 0.0);
  for (std::size_t e = 0; e < lp.num_entries(); ++e)
    act[lp.entry_row[e]] += lp.entry_value[e] * x[lp.entry_col[e]];
  std::map<std::string, RowViolation> by_kind;
  auto note = [&](const std::string& kind, double v, int k) {  // v veh beyond the limit at step k
    if (!(v > 1e-6)) return;
    RowViolation& w = by_kind[kind];
    w.total_veh += v;
    ++w.steps;
    if (v > w.max_veh) {
      w.max_veh = v;
      w.step = k;
    }
  };
  for (std::size_t r = 0; r < lp.num_rows(); ++r) {
    const std::size_t ord = static_cast<std::size_t>(lp.row_key[r] & 0xffffffffLL);
    const std::string& kind = b.row_kind.at(ord);
    if (kind.rfind("congestion", 0) == 0 || kind.rfind("conservation", 0) == 0) continue;
    note(kind, std::max(lp.row_lo[r] - act[r], act[r] - lp.row_hi[r]),
         static_cast<int>((lp.row_key[r] >> 32) / 2));
  }
  // Flow bounds: the group outflows (f <= the off-ramps' and last segment's capacity), the ramp
  // flows (r >= what the meter's least rate lets out, r <= capacity) and the upstream inflow.
  auto bound = [&](int c, const std::string& what, int k) {
    const double below = lp.col_lo[c] - x[c], above = x[c] - lp.col_hi[c];
    note(what + (below > above ? " lower bound" : " upper bound"), std::max(below, above), k);
  };
  for (int k = 0; k < b.K; ++k) {
    for (std::size_t g = 0; g < NG; ++g) bound(b.f_col[k][g], "outflow g" + std::to_string(g), k);
    for (std::size_t j = 0; j < J; ++j) bound(b.r_col[k][j], "ramp flow " + std::to_string(j), k);
    bound(b.u_col[k], "upstream inflow", k);
  }
  std::vector<RowViolation> out;
  for (auto& [kind, w] : by_kind) {
    w.kind = kind;
    out.push_back(w);
  }
  std::sort(out.begin(), out.end(),
            [](const RowViolation& a, const RowViolation& c) { return a.total_veh > c.total_veh; });
  return out;
}

}  // namespace lwrl
