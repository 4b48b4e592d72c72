// The metering LP (Gomes and Horowitz 2006, section 3) over cell groups and LP steps:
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
#include "agents/optimal/metering_lp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "agents/optimal/lp_cache.hpp"
#include "core/error.hpp"
#include "envs/ctm/ctm.hpp"
#include "envs/scenario/free_flow_splits.hpp"

namespace lwrl {
namespace {

struct CellFd {
  double length_m, vf_kph, w_kph, cap_vph, jam_veh;
};

CellFd cell_fd(const Cell& c) {
  const double kc = c.critical_density(), kj = c.jam_density();
  return {c.length_m, c.free_flow_speed_kph, c.capacity_vph_per_lane / (kj - kc),
          c.capacity_vph_per_lane * c.lanes, kj * c.lanes * c.length_m / 1000.0};
}

// A run of cells of one group entered at its first cell: by the group's mainline inflow (the
// group's first segment) or by on-ramps (the rest begin at an on-ramp's cell).
struct LpSegment {
  int group = 0, first_cell = 0, last_cell = 0;
  double w_frac = 0;  // slope of its receiving in the group's vehicles (below)
};

// The segments of every group, in corridor order; last[g]: the index of g's last segment.
std::vector<LpSegment> segments_of(const std::vector<LpCellGroup>& G, const Scenario& s,
                                   double lp_dt_s, std::vector<int>& last) {
  std::vector<LpSegment> out;
  last.assign(G.size(), 0);
  for (std::size_t g = 0; g < G.size(); ++g) {
    std::vector<int> starts{G[g].first_cell};
    for (const OnRamp& r : s.on_ramps)
      if (r.cell > G[g].first_cell && r.cell <= G[g].last_cell) starts.push_back(r.cell);
    std::sort(starts.begin(), starts.end());
    starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
    for (std::size_t i = 0; i < starts.size(); ++i) {
      const int seg_last = i + 1 < starts.size() ? starts[i + 1] - 1 : G[g].last_cell;
      // Receiving of a segment inside the group: the group's congested branch scaled to the
      // segment's capacity, F_x dt (n_jam,g - n_g) / (n_jam,g - n_crit,g) with n_crit,g the
      // cells' critical vehicles summed: never below F_x dt while every cell is in free flow
      // (the group's own line, w dt / L (n_jam,g - n_g), can be below it where the group's
      // cells differ). For a group of equal cells it is the group's line.
      double w_frac = G[g].w_frac;
      if (i > 0) {
        double cap = LinearProgram::kInf, crit = 0;
        for (int c = starts[i]; c <= seg_last; ++c)
          cap = std::min(cap, cell_fd(s.cells[c]).cap_vph);
        for (int c = G[g].first_cell; c <= G[g].last_cell; ++c)
          crit += s.cells[c].critical_density() * s.cells[c].lanes * s.cells[c].length_m / 1000.0;
        w_frac = cap * lp_dt_s / 3600.0 / (G[g].jam_veh - crit);
      }
      out.push_back({static_cast<int>(g), starts[i], seg_last, w_frac});
    }
    last[g] = static_cast<int>(out.size()) - 1;
  }
  return out;
}

bool is_multiple(double a, double b) {
  const double r = a / b;
  return r >= 1 - 1e-9 && std::abs(r - std::round(r)) < 1e-9;
}

[[noreturn]] void bad(const MeteringProblem& p, const std::string& what) {
  throw InputError("optimal metering LP (scenario '" + p.scenario.name + "'): " + what);
}

double resolve_lp_dt(const MeteringProblem& p, const MeteringLpOptions& o) {
  const double sim = p.scenario.sim_dt_s;
  if (o.lp_dt_s > 0) {
    if (!is_multiple(o.lp_dt_s, sim) || !is_multiple(p.decision_dt_s, o.lp_dt_s))
      bad(p, "lp_dt_s " + std::to_string(o.lp_dt_s) + " must be a multiple of sim_dt_s " +
                 std::to_string(sim) + " and divide decision_dt_s " +
                 std::to_string(p.decision_dt_s));
    return o.lp_dt_s;
  }
  const double half = p.decision_dt_s / 2;
  return is_multiple(half, sim) ? half : sim;
}

}  // namespace

// Cells joined into groups at least as long as the fastest wave travels in one LP step (CFL).
// A group never spans a change of the lane count (its capacity, the lowest of its cells', would
// otherwise cut the wider part): the corridor is cut into runs of equal lanes, and each run into
// as many groups of near-equal cell counts as its length allows (a run shorter than that joins
// the next). Free-flow and wave speeds are length-weighted harmonic means (the group's travel
// time is the sum of its cells'), jam vehicles the sum.
std::vector<LpCellGroup> group_cells(const Scenario& s, double lp_dt_s) {
  const int N = static_cast<int>(s.cells.size());
  double vmax = 0;
  for (const Cell& c : s.cells) {
    const CellFd fd = cell_fd(c);
    vmax = std::max({vmax, fd.vf_kph, fd.w_kph});
  }
  const double lmin = vmax / 3.6 * lp_dt_s * (1 - 1e-12);
  // Runs of equal lanes, a short run joined to the next (the last to the one before).
  std::vector<std::pair<int, int>> runs;
  for (int i = 0; i < N; ++i)
    if (i == 0 || s.cells[i].lanes != s.cells[i - 1].lanes) runs.push_back({i, i});
    else runs.back().second = i;
  auto length = [&](int a, int b) {
    double L = 0;
    for (int i = a; i <= b; ++i) L += s.cells[i].length_m;
    return L;
  };
  std::vector<std::pair<int, int>> merged;
  for (const auto& r : runs) {
    if (!merged.empty() && length(merged.back().first, merged.back().second) < lmin)
      merged.back().second = r.second;
    else merged.push_back(r);
  }
  if (merged.size() > 1 && length(merged.back().first, merged.back().second) < lmin) {
    merged[merged.size() - 2].second = merged.back().second;
    merged.pop_back();
  }
  // Each run into m groups, m = floor(length / lmin), cells shared out evenly (then lengthened
  // one cell at a time if an uneven cell length left a group short). (Cutting at ramp
  // boundaries instead, with longer groups, was tried: coarser groups cost more accuracy on
  // the i210e head than the exact ramp positions gained.)
  std::vector<std::pair<int, int>> spans;
  for (const auto& [a, b] : merged) {
    const int cells = b - a + 1;
    int m = std::max(1, static_cast<int>(length(a, b) / lmin));
    for (;; --m) {
      std::vector<std::pair<int, int>> part;
      bool ok = true;
      for (int t = 0, first = a; t < m; ++t) {
        const int last = a + (cells * (t + 1)) / m - 1;
        part.push_back({first, last});
        ok &= length(first, last) >= lmin;
        first = last + 1;
      }
      if (ok || m == 1) {
        spans.insert(spans.end(), part.begin(), part.end());
        break;
      }
    }
  }
  std::vector<LpCellGroup> groups;
  const double h = lp_dt_s / 3600.0;
  for (const auto& [a, b] : spans) {
    double L = 0, t_ff = 0, t_w = 0, cap = LinearProgram::kInf, jam = 0;
    for (int i = a; i <= b; ++i) {
      const CellFd fd = cell_fd(s.cells[i]);
      L += fd.length_m;
      t_ff += fd.length_m / fd.vf_kph;
      t_w += fd.length_m / fd.w_kph;
      cap = std::min(cap, fd.cap_vph);
      jam += fd.jam_veh;
    }
    const double L_km = L / 1000.0, vf = L / t_ff, w = L / t_w;
    LpCellGroup g;
    g.first_cell = a;
    g.last_cell = b;
    g.vf_kph = vf;
    g.vf_frac = vf * h / L_km;
    g.w_frac = w * h / L_km;
    g.capacity_veh = cap * h;
    g.jam_veh = jam;
    g.critical_veh = cap * L_km / vf;
    groups.push_back(g);
  }
  return groups;
}

MeteringPlan plan_optimal_metering(const MeteringProblem& p, const MeteringLpOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  // Unknown split ratios (solved by the CTM every step) at their free-flow values: the LP needs
  // fixed ones (envs/scenario/free_flow_splits.hpp).
  const Scenario s = with_free_flow_splits(p.scenario);
  const Ctm check(s);  // the CTM's own validation of the scenario (InputError)
  for (const auto& [name, v] : {std::pair<const char*, double>{"start_s", p.start_s},
                                {"duration_s", p.duration_s}, {"decision_dt_s", p.decision_dt_s},
                                {"upstream_queue", p.upstream_queue}})
    if (!std::isfinite(v)) bad(p, std::string(name) + " must be a finite number");
  if (!(p.duration_s > 0) || !(p.decision_dt_s > 0))
    bad(p, "duration_s and decision_dt_s must be positive");
  if (p.metered.empty()) bad(p, "the scenario has no metered on-ramp: there is nothing to plan");
  const std::size_t A = p.metered.size(), J = s.on_ramps.size();
  if (p.r_min_vph.size() != A || p.r_max_vph.size() != A)
    bad(p, "expected one r_min and one r_max per metered ramp (" + std::to_string(A) + ")");
  for (std::size_t a = 0; a < A; ++a) {
    if (p.metered[a] < 0 || p.metered[a] >= static_cast<int>(J))
      bad(p, "metered ramp index " + std::to_string(p.metered[a]) + " is not an on-ramp");
    if (!(p.r_min_vph[a] >= 0 && p.r_min_vph[a] <= p.r_max_vph[a]) ||
        !std::isfinite(p.r_max_vph[a]))
      bad(p, "metered ramp " + std::to_string(a) + ": need finite 0 <= r_min <= r_max, got " +
                 std::to_string(p.r_min_vph[a]) + " and " + std::to_string(p.r_max_vph[a]));
  }
  if (!is_multiple(p.decision_dt_s, s.sim_dt_s))
    bad(p, "decision_dt_s must be a multiple of sim_dt_s");
  if (!is_multiple(p.duration_s, p.decision_dt_s))
    bad(p, "duration_s must be a multiple of decision_dt_s");
  if (!(o.capacity_margin >= 0 && o.capacity_margin < 1))
    bad(p, "capacity_margin must lie in [0, 1)");
  if (!(o.flow_weight >= 0) || !(o.congestion_penalty >= 0) || !(o.terminal_weight >= 0) ||
      !std::isfinite(o.terminal_weight))
    bad(p, "flow_weight, congestion_penalty and terminal_weight must be non-negative");
  const double dt = resolve_lp_dt(p, o), h = dt / 3600.0;
  const int fine = static_cast<int>(std::lround(dt / s.sim_dt_s));
  const int per_decision = static_cast<int>(std::lround(p.decision_dt_s / dt));
  const int D = static_cast<int>(std::lround(p.duration_s / p.decision_dt_s));
  const int K = D * per_decision;
  std::vector<LpCellGroup> G = group_cells(s, dt);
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
  for (const LpCellGroup& g : G)
    if (g.vf_frac > 1 + 1e-9 || g.w_frac > 1 + 1e-9)
      bad(p, "the corridor is shorter than one LP step of free flow: use a smaller lp_dt_s");
  std::vector<int> group_of(N);
  for (std::size_t g = 0; g < NG; ++g)
    for (int i = G[g].first_cell; i <= G[g].last_cell; ++i) group_of[i] = static_cast<int>(g);
  std::vector<int> action_of(J, -1);
  for (std::size_t a = 0; a < A; ++a) action_of[p.metered[a]] = static_cast<int>(a);

  // Initial state, summed over each group.
  if (!p.vehicles.empty() && p.vehicles.size() != N) bad(p, "initial state: one value per cell");
  if (!p.queues.empty() && p.queues.size() != J) bad(p, "initial state: one queue per on-ramp");
  for (std::size_t i = 0; i < p.vehicles.size(); ++i)
    if (!(p.vehicles[i] >= 0 && p.vehicles[i] <= check.jam_vehicles(i) * (1 + 1e-9)))
      bad(p, "initial state: cell " + std::to_string(i) + " holds " +
                 std::to_string(p.vehicles[i]) + " vehicles, outside [0, jam = " +
                 std::to_string(check.jam_vehicles(i)) + "]");
  for (std::size_t j = 0; j < p.queues.size(); ++j) {
    const double limit = o.queue_limits ? s.on_ramps[j].queue_limit_veh : LinearProgram::kInf;
    if (!(p.queues[j] >= 0 && p.queues[j] <= limit * (1 + 1e-9)) || !std::isfinite(p.queues[j]))
      bad(p, "initial state: on-ramp " + std::to_string(j) + " queue " +
                 std::to_string(p.queues[j]) + " outside [0, queue limit " +
                 std::to_string(limit) + "]");
  }
  if (!(p.upstream_queue >= 0)) bad(p, "initial state: the upstream queue must be >= 0");
  std::vector<double> n0(NG, 0.0), q0(J, 0.0);
  for (std::size_t i = 0; i < p.vehicles.size(); ++i)
    n0[group_of[i]] += std::min(p.vehicles[i], check.jam_vehicles(i));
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

  LinearProgram lp;
  const double inf = LinearProgram::kInf;
  // Arrivals of every step; a queue at step k holds at most its start plus all arrivals so far.
  std::vector<double> d_up(K);
  std::vector<std::vector<double>> d_ramp(K, std::vector<double>(J));
  for (int k = 0; k < K; ++k) {
    d_up[k] = arrivals(s.mainline_demand_vph, k);
    for (std::size_t j = 0; j < J; ++j) d_ramp[k][j] = arrivals(s.on_ramps[j].demand_vph, k);
  }
  // State columns k = 0..K (k = 0 fixed; k = K carries no cost).
  std::vector<std::vector<int>> n(K + 1, std::vector<int>(NG)), q(K + 1, std::vector<int>(J));
  std::vector<int> Q(K + 1);
  std::vector<double> q_most(q0), Q_most(K + 1, p.upstream_queue);
  for (int k = 0; k <= K; ++k) {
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
  const std::vector<LpSegment> segments = segments_of(G, s, dt, last_segment);
  std::vector<int> segment_of_ramp(J, 0);  // the segment each on-ramp enters
  for (std::size_t j = 0; j < J; ++j)
    for (std::size_t sg = 0; sg < segments.size(); ++sg)
      if (segments[sg].first_cell <= s.on_ramps[j].cell && s.on_ramps[j].cell <= segments[sg].last_cell)
        segment_of_ramp[j] = static_cast<int>(sg);
  std::vector<int> first_segment(NG, 0);
  for (std::size_t g = 1; g < NG; ++g) first_segment[g] = last_segment[g - 1] + 1;
  // [k][segment]: the segment's capacity row (its entries, for the replay's merge test).
  struct RowRef {
    std::size_t first = 0, end = 0;
    double hi = 0;
  };
  std::vector<std::vector<RowRef>> seg_row_k(K), seg_recv_k(K);
  std::vector<std::vector<int>> f_col(K, std::vector<int>(NG)), r_col(K, std::vector<int>(J));
  std::vector<int> u_col(K);
  std::vector<std::vector<double>> bbar_k(K), alpha_k(K);
  for (int k = 0; k < K; ++k) {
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
    }
    lp.add_row(-inf, d_up[k], {{fu, 1}, {Q[k], -1}});
    lp.add_row(d_up[k], d_up[k], {{Q[k + 1], 1}, {Q[k], -1}, {fu, 1}});
    for (std::size_t g = 0; g < NG; ++g) {
      // Inflow terms of group g: the upstream flow (after the diverge) and its on-ramps.
      auto add_inflow = [&](double sign) {
        if (g == 0) lp.add_term(fu, sign);
        else lp.add_term(f[g - 1], sign * bbar[g - 1]);
        for (std::size_t j = 0; j < J; ++j)
          if (group_of[s.on_ramps[j].cell] == static_cast<int>(g)) lp.add_term(r[j], sign);
      };
      lp.add_row_begin(0, 0);  // conservation
      lp.add_term(n[k + 1][g], 1);
      lp.add_term(n[k][g], -1);
      lp.add_term(f[g], 1);
      add_inflow(-1);
      lp.add_row_begin(-inf, 0);  // sending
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
      if (k > 0 && o.congestion_penalty > 0) {  // e >= n - n_crit
        const int e = lp.add_col(0, std::max(0.0, G[g].jam_veh - G[g].critical_veh),
                                 o.congestion_penalty);
        lp.add_row(-G[g].critical_veh, inf, {{e, 1}, {n[k][g], -1}});
      }
    }
  }
  const double build_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const LpSolution sol = solve_lp_cached(
      lp, o.what.empty() ? "optimal metering LP (scenario '" + s.name + "')" : o.what, o.solver);

  MeteringPlan plan;
  plan.lp_dt_s = dt;
  plan.groups = static_cast<int>(NG);
  plan.steps = K;
  plan.rows = lp.num_rows();
  plan.cols = lp.num_cols();
  plan.build_s = build_s;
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
        sending[g] = sol.x[Q[k]] + arrivals(s.mainline_demand_vph, k);
      } else {
        upstream[g] = sol.x[f_col[k][g - 1]];
        sending[g] = std::min(alpha_k[k][g - 1] * sol.x[n[k][g - 1]], G[g - 1].capacity_veh);
      }
      inflow[g] = (g == 0 ? 1.0 : bbar_k[k][g - 1]) * upstream[g];
    }
    for (std::size_t j = 0; j < J; ++j) inflow[group_of[s.on_ramps[j].cell]] += sol.x[r_col[k][j]];
    auto full = [](double flow, double cap) { return flow >= cap - 1e-6 * std::max(1.0, cap); };
    for (std::size_t j = 0; j < J; ++j) {
      const int a = action_of[j];
      if (a < 0) continue;
      const std::size_t g = static_cast<std::size_t>(group_of[s.on_ramps[j].cell]);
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

}  // namespace lwrl
