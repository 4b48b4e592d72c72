// The metering LP's columns and rows (Gomes and Horowitz 2006, section 3) over cell groups and
// LP steps, for a problem validate() accepted:
//   n_g(k+1) = n_g(k) + in_g(k) - f_g(k)                 conservation, in_g = bbar f_{g-1} + sum r
//   f_g(k) <= alpha_g n_g(k) + sum_j theta_j r_j(k),  f_g(k) <= F dt   sending and capacity
//   in_x(k) <= w_x (n_jam - n_g(k)),  in_x(k) <= F_x dt  receiving and capacity per segment x
//   q_j(k+1) = q_j(k) + d_j(k) - r_j(k),  r_j <= q_j + d_j,  r_j <= R_j dt,  r_j <= c_j dt
//   r_min <= c_j(decision) <= r_max,  q_j <= queue limit
//   min sum_k [sum_g n_g(k) + sum_j q_j(k)] - eps sum_k (K - k)/K (flows)  (+ congestion penalty)
// bbar = the share of the upstream group's outflow that stays on the mainline, as envs/ctm
// applies the diverges: at one node (one cell's off-ramps) 1 - sum beta, and across the nodes
// inside a group one after another, prod over its cells (1 - sum beta of the cell) (a FIFO
// diverge: the off-ramp flow is a share of f, so the off-ramp also waits when the mainline
// cannot receive). A segment is the run of a group's cells from its first cell or from an
// on-ramp's cell to the next such cell: a ramp counts only against the cells downstream of it
// (in_x: the flow into segment x), and alpha, theta count a vehicle in the group only for the
// cells it passes (below). Every column has finite bounds the model implies (queues by what
// can have arrived, densities by jam), so that the solver never meets an unbounded column.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "agents/optimal/metering_lp_detail.hpp"
#include "envs/ctm/ctm.hpp"

namespace lwrl::metering_lp {

BuiltLp build(const MeteringProblem& p, const MeteringLpOptions& o, const Scenario& s) {
  const Ctm cells(s);  // jam vehicles of every cell, as the CTM computes them
  const std::size_t A = p.metered.size(), J = s.on_ramps.size();
  BuiltLp b;
  const double dt = b.dt = resolve_lp_dt(p, o), h = b.h = dt / 3600.0;
  const int fine = static_cast<int>(std::lround(dt / s.sim_dt_s));
  const int per_decision = b.per_decision = static_cast<int>(std::lround(p.decision_dt_s / dt));
  const int D = b.D = static_cast<int>(std::lround(p.duration_s / p.decision_dt_s));
  const int K = b.K = D * per_decision;
  std::vector<LpCellGroup>& G = b.G = group_cells(s, dt);
  // Headroom below the capacity of groups with a capacity drop: a plan at exactly capacity
  // tips the replay into congestion, and in envs/ctm congestion costs the drop.
  for (LpCellGroup& g : G) {
    bool drop = false;
    for (int c = g.first_cell; c <= g.last_cell; ++c) drop |= s.cells[c].capacity_drop > 0;
    if (!drop) continue;
    g.capacity_veh *= 1.0 - o.capacity_margin;
    g.critical_veh *= 1.0 - o.capacity_margin;
  }
  const std::size_t NG = G.size(), N = s.cells.size();
  std::vector<int> group_of(N);
  for (std::size_t g = 0; g < NG; ++g)
    for (int i = G[g].first_cell; i <= G[g].last_cell; ++i) group_of[i] = static_cast<int>(g);
  std::vector<int>& action_of = b.action_of;
  action_of.assign(J, -1);
  for (std::size_t a = 0; a < A; ++a) action_of[p.metered[a]] = static_cast<int>(a);

  // Initial state, summed over each group.
  std::vector<double> n0(NG, 0.0), q0(J, 0.0);
  for (std::size_t i = 0; i < p.vehicles.size(); ++i)
    n0[group_of[i]] += std::min(p.vehicles[i], cells.jam_vehicles(i));
  for (std::size_t j = 0; j < p.queues.size(); ++j)
    q0[j] = std::min(p.queues[j], o.queue_limits ? s.on_ramps[j].queue_limit_veh : LinearProgram::kInf);
  for (std::size_t g = 0; g < NG; ++g) n0[g] = std::min(n0[g], G[g].jam_veh);

  // Arrivals per LP step (the CTM's fine steps summed) and mean split ratios.
  auto arrivals = [&](const Profile& prof, int k) {
    double v = 0;
    for (int f = 0; f < fine; ++f) v += prof.at(p.start_s + k * dt + f * s.sim_dt_s);
    return v * s.sim_dt_s / 3600.0;
  };
  auto mean_split = [&](const Profile& prof, int k) {
    double v = 0;
    for (int f = 0; f < fine; ++f) v += prof.at(p.start_s + k * dt + f * s.sim_dt_s);
    return v / fine;
  };

  LinearProgram& lp = b.lp;
  const double inf = LinearProgram::kInf;
  // Arrivals of every step; a queue at step k holds at most its start plus all arrivals so far.
  std::vector<double>& d_up = b.d_up;
  d_up.resize(K);
  std::vector<std::vector<double>> d_ramp(K, std::vector<double>(J));
  for (int k = 0; k < K; ++k) {
    d_up[k] = arrivals(s.mainline_demand_vph, k);
    for (std::size_t j = 0; j < J; ++j) d_ramp[k][j] = arrivals(s.on_ramps[j].demand_vph, k);
  }
  // State columns k = 0..K (k = 0 fixed; k = K carries no cost).
  std::vector<std::vector<int>>& n = b.n;
  std::vector<std::vector<int>>& q = b.q;
  std::vector<int>& Q = b.Q;
  n.assign(K + 1, std::vector<int>(NG));
  q.assign(K + 1, std::vector<int>(J));
  Q.resize(K + 1);
  std::vector<double> q_most(q0), Q_most(K + 1, p.upstream_queue);
  for (int k = 0; k <= K; ++k) {
    lp.begin_block(2 * k);  // blocks (warm-start keys): the state at k, then step k's flows
    const double c = k < K ? 1.0 : o.terminal_weight;
    if (k > 0) Q_most[k] = Q_most[k - 1] + d_up[k - 1];
    for (std::size_t g = 0; g < NG; ++g)
      n[k][g] = k == 0 ? lp.add_col(n0[g], n0[g], c) : lp.add_col(0, G[g].jam_veh, c);
    for (std::size_t j = 0; j < J; ++j) {
      const double limit = o.queue_limits ? s.on_ramps[j].queue_limit_veh : inf;
      if (k > 0) q_most[j] += d_ramp[k - 1][j];
      q[k][j] = k == 0 ? lp.add_col(q0[j], q0[j], c) : lp.add_col(0, std::min(limit, q_most[j]), c);
    }
    Q[k] = k == 0 ? lp.add_col(p.upstream_queue, p.upstream_queue, c)
                  : lp.add_col(0, Q_most[k], c);
  }

  std::vector<int> last_segment;
  const std::vector<LpSegment>& segments = b.segments = segments_of(G, s, dt, last_segment);
  std::vector<int>& segment_of_ramp = b.segment_of_ramp;  // the segment each on-ramp enters
  segment_of_ramp.assign(J, 0);
  for (std::size_t j = 0; j < J; ++j)
    for (std::size_t sg = 0; sg < segments.size(); ++sg)
      if (segments[sg].first_cell <= s.on_ramps[j].cell && s.on_ramps[j].cell <= segments[sg].last_cell)
        segment_of_ramp[j] = static_cast<int>(sg);
  std::vector<int> first_segment(NG, 0);
  for (std::size_t g = 1; g < NG; ++g) first_segment[g] = last_segment[g - 1] + 1;
  // [k][segment]: the segment's rows (their entries, for the replay's merge test).
  std::vector<std::vector<RowRef>>& seg_row_k = b.seg_row_k;
  std::vector<std::vector<RowRef>>& seg_recv_k = b.seg_recv_k;
  seg_row_k.resize(K);
  seg_recv_k.resize(K);
  std::vector<std::vector<int>>& f_col = b.f_col;
  std::vector<std::vector<int>>& r_col = b.r_col;
  f_col.assign(K, std::vector<int>(NG));
  r_col.assign(K, std::vector<int>(J));
  std::vector<int>& u_col = b.u_col;
  u_col.resize(K);
  std::vector<std::vector<double>>& bbar_k = b.bbar_k;
  std::vector<std::vector<double>>& alpha_k = b.alpha_k;
  bbar_k.resize(K);
  alpha_k.resize(K);
  for (int k = 0; k < K; ++k) {
    lp.begin_block(2 * k + 1);
    std::vector<int>& f = f_col[k];
    std::vector<int>& r = r_col[k];
    std::vector<double>& bbar = bbar_k[k];
    bbar.assign(NG, 1.0);
    seg_row_k[k].resize(segments.size());
    seg_recv_k[k].resize(segments.size());
    const double reward = -o.flow_weight * (K - k) / K;
    // Off-ramp splits of each group, applied as envs/ctm does (see the top); a group's outflow
    // is capped by its off-ramps' capacity (each takes its share of the group's outflow).
    // pass[c]: the share of cell c's outflow that stays on the mainline (1 - sum beta of its
    // node); bbar[g] the product over the group's cells.
    std::vector<double> f_cap(NG, LinearProgram::kInf), cell_cap(N), pass(N, 1.0);
    for (std::size_t c = 0; c < N; ++c)
      cell_cap[c] = cell_fd(s.cells[c]).cap_vph * h *
                    (s.cells[c].capacity_drop > 0 ? 1.0 - o.capacity_margin : 1.0);
    for (std::size_t o1 = 0; o1 < s.off_ramps.size();) {
      const int cell = s.off_ramps[o1].cell, g = group_of[cell];
      std::size_t o2 = o1;
      double beta_node = 0;
      for (; o2 < s.off_ramps.size() && s.off_ramps[o2].cell == cell; ++o2)
        beta_node += mean_split(s.off_ramps[o2].split, k);
      for (std::size_t o = o1; o < o2; ++o) {
        const double share = mean_split(s.off_ramps[o].split, k) * bbar[g];
        if (share > 0) f_cap[g] = std::min(f_cap[g], s.off_ramps[o].capacity_vph * h / share);
      }
      pass[cell] *= std::max(1.0 - beta_node, 0.0);
      bbar[g] *= std::max(1.0 - beta_node, 0.0);
      o1 = o2;
    }
    // Capacity of a segment (cells x..y of a group, entered at x): flow into x times the pass
    // shares up to cell c is the flow through c, at most c's capacity.
    auto segment_cap = [&](int x, int y) {
      double cap = LinearProgram::kInf, through = 1;
      for (int c = x; c <= y; ++c) {
        if (through > 0) cap = std::min(cap, cell_cap[c] / through);
        through *= pass[c];
      }
      return std::min(cap, 1e12);
    };
    auto through = [&](int x, int c) {  // share of the flow into cell x that reaches cell c
      double t = 1;
      for (int i = x; i < c; ++i) t *= pass[i];
      return t;
    };
    // Sending: in free flow a vehicle stays in group g for the travel time of the cells it
    // passes, so at steady state n_g = (m tau_a + sum_j r_j tau_j) / dt, with tau_x = sum over
    // the cells c from x to the group's end of the share of the flow into x that reaches c
    // times c's travel time (m: the mainline inflow, entering at the first cell a; r_j: an
    // on-ramp entering at its cell). The sending row f_g <= alpha n_g + sum_j theta_j r_j with
    // alpha = dt / tau_a and theta_j = 1 - tau_j / tau_a has that steady state: a vehicle that
    // leaves by an off-ramp inside the group, or enters at a ramp inside it, is not counted
    // as if it travelled the whole group. (No off-ramp and no ramp inside: alpha = vf dt / L.)
    auto tau = [&](int x, int last) {
      double t = 0, share = 1;
      for (int c = x; c <= last; ++c) {
        t += share * s.cells[c].length_m / 1000.0 / s.cells[c].free_flow_speed_kph;
        share *= pass[c];
      }
      return t;
    };
    std::vector<double>& alpha = alpha_k[k];
    alpha.assign(NG, 0.0);
    std::vector<double> theta(J, 0.0);
    // What each row of a step's block is, by its place in the block (the same in every block:
    // step 0 skips the rows it lacks), for diagnostics (metering_lp_check.hpp).
    auto row_kind = [&](std::string what) {
      if (k == 0) b.row_kind.push_back(std::move(what));
    };
    for (std::size_t g = 0; g < NG; ++g) {
      const double tau_a = tau(G[g].first_cell, G[g].last_cell);
      alpha[g] = std::min(1.0, tau_a > 0 ? h / tau_a : 1.0);
      for (std::size_t j = 0; j < J; ++j) {
        const int cj = s.on_ramps[j].cell;
        if (group_of[cj] == static_cast<int>(g) && cj > G[g].first_cell && tau_a > 0)
          theta[j] = std::max(0.0, 1.0 - tau(cj, G[g].last_cell) / tau_a);
      }
    }
    // The group's outflow passed every cell downstream of its last entry.
    for (std::size_t g = 0; g < NG; ++g) {
      const LpSegment& last = segments[last_segment[g]];
      const double t = through(G[g].first_cell, last.first_cell);
      if (t > 0) f_cap[g] = std::min(f_cap[g], segment_cap(last.first_cell, last.last_cell) / t);
    }
    for (std::size_t g = 0; g < NG; ++g) f[g] = lp.add_col(0, f_cap[g], reward);
    const int fu = u_col[k] = lp.add_col(0, Q_most[k] + d_up[k], reward);
    for (std::size_t j = 0; j < J; ++j) {
      const OnRamp& ramp = s.on_ramps[j];
      const double d_j = d_ramp[k][j];
      const int a = action_of[j];
      // A metered ramp discharges at least min(r_min, arrivals): the CTM's meter never holds a
      // ramp below r_min (unless the merge itself is congested, which the plan avoids).
      const double lo = a >= 0 ? std::min({p.r_min_vph[a] * h, d_j, ramp.capacity_vph * h}) : 0;
      // The meter: r <= r_max dt (the replayed rate is read off the flows, below).
      const double hi = (a >= 0 ? std::min(ramp.capacity_vph, p.r_max_vph[a]) : ramp.capacity_vph) * h;
      r[j] = lp.add_col(lo, hi, reward);
      lp.add_row(-inf, d_j, {{r[j], 1}, {q[k][j], -1}});                  // r <= q + d
      lp.add_row(d_j, d_j, {{q[k + 1][j], 1}, {q[k][j], -1}, {r[j], 1}});  // queue balance
      row_kind("ramp r <= q + d (ramp " + std::to_string(j) + ")");
      row_kind("queue balance (ramp " + std::to_string(j) + ")");
    }
    lp.add_row(-inf, d_up[k], {{fu, 1}, {Q[k], -1}});
    lp.add_row(d_up[k], d_up[k], {{Q[k + 1], 1}, {Q[k], -1}, {fu, 1}});
    row_kind("upstream fu <= Q + d");
    row_kind("upstream balance");
    for (std::size_t g = 0; g < NG; ++g) {
      // Inflow terms of group g: the upstream flow (after the diverge) and its on-ramps.
      auto add_inflow = [&](double sign) {
        if (g == 0) lp.add_term(fu, sign);
        else lp.add_term(f[g - 1], sign * bbar[g - 1]);
        for (std::size_t j = 0; j < J; ++j)
          if (group_of[s.on_ramps[j].cell] == static_cast<int>(g)) lp.add_term(r[j], sign);
      };
      const std::string in_g = " g" + std::to_string(g);
      lp.add_row_begin(0, 0);  // conservation
      row_kind("conservation" + in_g);
      lp.add_term(n[k + 1][g], 1);
      lp.add_term(n[k][g], -1);
      lp.add_term(f[g], 1);
      add_inflow(-1);
      lp.add_row_begin(-inf, 0);  // sending
      row_kind("sending" + in_g);
      lp.add_term(f[g], 1);
      lp.add_term(n[k][g], -alpha[g]);
      for (std::size_t j = 0; j < J; ++j)
        if (group_of[s.on_ramps[j].cell] == static_cast<int>(g)) lp.add_term(r[j], -theta[j]);
      // Receiving and capacity of every segment of the group (rather than all its inflow
      // against the group's receiving and its least capacity): the flow into a segment is the
      // group's mainline inflow and the on-ramps that enter at or upstream of it, each times
      // its share that passes the off-ramps in between. Receiving: at most w_x (n_jam,g - n_g)
      // (the group's own for its first segment; segments_of). Capacity: at most the least
      // capacity of the segment's cells (scaled for the off-ramps inside it). So a ramp
      // entering at a cell counts only against the cells downstream of it, as in the CTM.
      for (int sg = first_segment[g]; sg <= last_segment[g]; ++sg) {
        const LpSegment& seg = segments[sg];
        auto add_segment_inflow = [&] {
          const double t = through(G[g].first_cell, seg.first_cell);
          if (g == 0) lp.add_term(fu, t);
          else lp.add_term(f[g - 1], bbar[g - 1] * t);
          for (std::size_t j = 0; j < J; ++j) {
            const int cj = s.on_ramps[j].cell;
            if (group_of[cj] == static_cast<int>(g) && cj <= seg.first_cell)
              lp.add_term(r[j], through(cj, seg.first_cell));
          }
        };
        const std::string cells = in_g + " cells " + std::to_string(seg.first_cell) + "-" +
                                  std::to_string(seg.last_cell);
        row_kind("receiving" + cells);
        row_kind("capacity" + cells);
        RowRef& recv = seg_recv_k[k][sg];
        recv.hi = seg.w_frac * G[g].jam_veh;
        recv.first = lp.num_entries();
        lp.add_row_begin(-inf, recv.hi);  // receiving
        add_segment_inflow();
        recv.end = lp.num_entries();
        lp.add_term(n[k][g], seg.w_frac);  // (after the inflow terms: not in the flow sum)
        RowRef& row = seg_row_k[k][sg];
        row.hi = segment_cap(seg.first_cell, seg.last_cell);
        row.first = lp.num_entries();
        lp.add_row_begin(-inf, row.hi);  // capacity
        add_segment_inflow();
        row.end = lp.num_entries();
      }
      if (o.congestion_penalty > 0) row_kind("congestion penalty" + in_g);
      if (k > 0 && o.congestion_penalty > 0) {  // e >= n - n_crit
        const int e = lp.add_col(0, std::max(0.0, G[g].jam_veh - G[g].critical_veh),
                                 o.congestion_penalty);
        lp.add_row(-G[g].critical_veh, inf, {{e, 1}, {n[k][g], -1}});
      } else if (o.congestion_penalty > 0) {
        lp.skip(1, 1);  // the same positions as in the other steps' blocks
      }
    }
  }
  b.ramp_group.resize(J);
  for (std::size_t j = 0; j < J; ++j) b.ramp_group[j] = group_of[s.on_ramps[j].cell];
  return b;
}

}  // namespace lwrl::metering_lp
