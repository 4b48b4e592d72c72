// The CTM's multi-class step (docs/ctm.md, "HOV lanes and vehicle types"): BeATS's multi-
// commodity CTM with the proportional node model. A cell with n vehicles, n_c of type c, sends
// S_c = S n_c / n. At node i the inputs k are the general-purpose cell i-1 (the source queue at
// i = 0), the HOV cell beside it and the on-ramps of cell i; the outputs o the general-purpose
// cell i (the exit at i = N), the HOV cell beside it and the off-ramps of cell i-1. With split
// ratios beta_koc per input, output and type (unknown ones solved by split_solver.hpp, input by
// input and type by type: general purpose, on-ramps, HOV),
//   D_o = sum_kc S_kc beta_koc,  r_o = max(1, D_o / R_o),  r_k = max_(o: sum_c beta_koc > 0) r_o,
// and type c of input k sends S_kc / r_k, shared in beta_koc (BeATS's proportional flow solver).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "envs/ctm/ctm.hpp"
#include "envs/ctm/split_solver.hpp"
#include "envs/scenario/validate.hpp"

namespace lwrl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void bad(const Scenario& s, const std::string& what) {
  throw InputError("scenario '" + s.name + "': " + what);
}

bool ratios_ok(const Profile& p) {
  for (double v : p.values)
    if (!std::isnan(v) && !(v >= 0 && v <= 1)) return false;
  return std::isfinite(p.dt_s) && p.dt_s > 0 && std::isfinite(p.start_s);
}

bool demand_ok(const Profile& p) {
  for (double v : p.values)
    if (!(v >= 0) || !std::isfinite(v)) return false;
  return std::isfinite(p.dt_s) && p.dt_s > 0 && std::isfinite(p.start_s);
}

}  // namespace

void Ctm::init_multi_class(const Scenario& s) {
  multi_ = true;
  const std::size_t N = n_.size(), R = queue_.size(), H = s.hov_cells.size();
  const std::size_t C = std::max<std::size_t>(1, s.vehicle_types.size());
  mc_.types = static_cast<int>(C);
  auto by_type = [&](const std::vector<Profile>& p, const std::string& what) {
    if (!p.empty() && p.size() != C)
      bad(s, what + ": " + std::to_string(p.size()) + " demand profiles by type for " +
                 std::to_string(C) + " vehicle types");
    for (const Profile& q : p)
      if (!demand_ok(q)) bad(s, what + ": demand by type must be finite, non-negative values with dt_s > 0");
  };
  by_type(s.mainline_demand_by_type_vph, "mainline");
  for (std::size_t j = 0; j < R; ++j) by_type(s.on_ramps[j].demand_by_type_vph, "on-ramp " + std::to_string(j));
  mc_.hov_at.assign(N, -1);
  for (std::size_t h = 0; h < H; ++h) {
    const HovCell& c = s.hov_cells[h];
    const std::string at = "HOV cell " + std::to_string(h) + ": ";
    if (c.beside < 0 || c.beside >= static_cast<int>(N))
      bad(s, at + "beside " + std::to_string(c.beside) + " is outside the mainline");
    if (h > 0 && c.beside <= s.hov_cells[h - 1].beside)
      bad(s, at + "HOV cells must be ordered by the cell they run beside, one per cell");
    const std::string problem = cell_problem(c.cell, s.sim_dt_s);
    if (!problem.empty()) bad(s, at + problem);
    if (std::abs(c.cell.length_m - s.cells[c.beside].length_m) > 1e-6 * s.cells[c.beside].length_m)
      bad(s, at + "length_m must be the length of mainline cell " + std::to_string(c.beside));
    if (!(c.initial_vehicles >= 0) || !std::isfinite(c.initial_vehicles))
      bad(s, at + "initial_vehicles must be finite and non-negative");
    mc_.hov_at[c.beside] = static_cast<int>(h);
    mc_.hov_beside.push_back(c.beside);
  }
  mc_.n.assign((N + H) * C, 0.0);
  mc_.dn.assign((N + H) * C, 0.0);
  mc_.queue.assign(R * C, 0.0);
  mc_.upstream.assign(C, 0.0);
  mc_.hov_total.assign(H, 0.0);
  mc_.mix.assign((1 + R) * C, Profile{});
  for (std::size_t c = 0; c < s.mainline_demand_by_type_vph.size(); ++c) mc_.mix[c] = s.mainline_demand_by_type_vph[c];
  // A source without its own mix takes the mainline's (equal shares where it has none).
  for (std::size_t j = 0; j < R; ++j)
    for (std::size_t c = 0; c < C; ++c)
      mc_.mix[(1 + j) * C + c] = s.on_ramps[j].demand_by_type_vph.empty() ? mc_.mix[c]
                                                                           : s.on_ramps[j].demand_by_type_vph[c];
  mc_.share.assign((1 + R) * C, 1.0 / C);
  // Input slots per node: general purpose, HOV, the node's on-ramps.
  std::size_t max_slots = 2, max_outputs = 2;
  mc_.slot_begin.assign(N + 2, 0);
  for (const Node& nd : special_) {
    const std::size_t slots = 2 + static_cast<std::size_t>(nd.on_end - nd.on_begin);
    mc_.slot_begin[nd.index + 1] = mc_.slot_begin[nd.index] + static_cast<int>(slots);
    max_slots = std::max(max_slots, slots);
    max_outputs = std::max(max_outputs, 2 + static_cast<std::size_t>(nd.off_end - nd.off_begin));
  }
  mc_.choice_of.assign(static_cast<std::size_t>(mc_.slot_begin[N + 1]) * C, -1);
  for (std::size_t q = 0; q < s.lane_choices.size(); ++q) {
    const LaneChoice& l = s.lane_choices[q];
    const std::string at = "lane choice " + std::to_string(q) + " (node " + std::to_string(l.node) + "): ";
    if (l.node < 0 || l.node > static_cast<int>(N)) bad(s, at + "the node is outside the mainline");
    if (l.type < 0 || l.type >= static_cast<int>(C))
      bad(s, at + "type " + std::to_string(l.type) + " is not one of the " + std::to_string(C) + " vehicle types");
    const Node& nd = special_[static_cast<std::size_t>(l.node)];
    int slot = 0;
    if (l.input == LaneChoice::kFromHov) {
      if (l.node == 0 || mc_.hov_at[l.node - 1] < 0) bad(s, at + "no HOV cell upstream of the node");
      slot = 1;
    } else if (l.input >= 0) {
      if (l.input < nd.on_begin || l.input >= nd.on_end)
        bad(s, at + "on-ramp " + std::to_string(l.input) + " does not merge at this node");
      slot = 2 + l.input - nd.on_begin;
    } else if (l.input != LaneChoice::kFromGeneral) {
      bad(s, at + "input must be the general-purpose cell, the HOV cell or an on-ramp");
    }
    if (l.node == static_cast<int>(N) || mc_.hov_at[l.node] < 0) bad(s, at + "no HOV cell downstream of the node");
    if (!ratios_ok(l.to_hov)) bad(s, at + "to_hov must be in [0, 1], or NaN where unknown");
    mc_.choice_of[(static_cast<std::size_t>(mc_.slot_begin[l.node] + slot)) * C + l.type] = static_cast<int>(mc_.choice.size());
    mc_.choice.push_back(l.to_hov);
  }
  mc_.w_send.assign(max_slots * C, 0.0);
  mc_.w_beta.assign(max_slots * C * max_outputs, 0.0);
  mc_.w_total.assign(max_slots, 0.0);
  for (auto* w : {&mc_.w_supply, &mc_.w_known, &mc_.w_ratio}) w->assign(max_outputs, 0.0);
  mix_time_s_ = std::isfinite(s.day_start_s) ? s.day_start_s : s.mainline_demand_vph.start_s;
}

void Ctm::step_multi_class(double t_s, span<const double> rate_vph) {
  const std::size_t N = n_.size(), H = num_hov_cells(), R = queue_.size();
  const std::size_t C = static_cast<std::size_t>(mc_.types);
  const double h = dt_s_ / 3600.0;
  totals_.veh_s_queue += vehicles_in_queues() * dt_s_;
  // Sending and receiving of every cell, on its vehicles of all types.
  for (std::size_t i = 0; i < N + H; ++i) {
    const double n = i < N ? n_[i] : mc_.hov_total[i - N];
    const double cap = n > ncrit_[i] ? cap_dropped_[i] : cap_[i];
    send_[i] = std::min(vf_frac_[i] * n, cap);
    recv_[i] = std::min(w_frac_[i] * (njam_[i] - n), cap_[i]);
    in_[i] = out_[i] = 0;
  }
  std::fill(mc_.dn.begin(), mc_.dn.end(), 0.0);
  // Each source's demand mix now (equal shares where its profiles give nothing).
  for (std::size_t src = 0; src <= R; ++src) {
    double sum = 0;
    for (std::size_t c = 0; c < C; ++c) sum += mc_.mix[src * C + c].at(t_s);
    for (std::size_t c = 0; c < C; ++c)
      mc_.share[src * C + c] = sum > 0 ? mc_.mix[src * C + c].at(t_s) / sum : 1.0 / C;
  }
  const double up_arrival = mainline_demand_.at(t_s) * demand_factor_[0] * h;
  totals_.demand_veh += up_arrival;
  upstream_queue_ += up_arrival;
  for (std::size_t c = 0; c < C; ++c) mc_.upstream[c] += up_arrival * mc_.share[c];
  for (std::size_t j = 0; j < R; ++j) {
    const double arrival = on_ramps_[j].demand_vph.at(t_s) * demand_factor_[1 + j] * h;
    totals_.demand_veh += arrival;
    queue_[j] += arrival;
    for (std::size_t c = 0; c < C; ++c) mc_.queue[j * C + c] += arrival * mc_.share[(1 + j) * C + c];
    double s = std::min(queue_[j], on_cap_[j]);
    if (on_metered_[j] && !rate_vph.empty()) {
      const double r = rate_vph[j];
      if (!(r >= 0)) s = 0;
      else if (r * h < s) s = r * h;
    }
    on_send_[j] = s;
    on_flow_vph_[j] = 0;
  }
  for (std::size_t j = 0; j < off_split_.size(); ++j) {
    off_split_[j] = off_ramps_[j].split.at(t_s);
    off_flow_vph_[j] = 0;
  }
  for (const Node& nd : special_) multi_class_node(nd, t_s);
  // Bounded ramp queues spill back the excess, every type in its share.
  for (std::size_t j = 0; j < R; ++j) {
    double q = 0;
    for (std::size_t c = 0; c < C; ++c) q += (mc_.queue[j * C + c] = std::max(mc_.queue[j * C + c], 0.0));
    if (q > on_limit_[j]) {
      totals_.spilled_veh += q - on_limit_[j];
      for (std::size_t c = 0; c < C; ++c) mc_.queue[j * C + c] *= on_limit_[j] / q;
      q = on_limit_[j];
    }
    queue_[j] = q;
  }
  double up = 0;
  for (std::size_t c = 0; c < C; ++c) up += (mc_.upstream[c] = std::max(mc_.upstream[c], 0.0));
  upstream_queue_ = up;
  totals_.entered_veh = totals_.demand_veh - totals_.spilled_veh;
  // Conservation update per type and the time / distance integrals over both lane groups.
  double veh = 0, veh_m = 0, veh_s_ff = 0;
  for (std::size_t i = 0; i < N + H; ++i) {
    veh += i < N ? n_[i] : mc_.hov_total[i - N];
    const double moved = 0.5 * (in_[i] + out_[i]);
    veh_m += moved * length_m_[i];
    veh_s_ff += moved * tff_s_[i];
    double total = 0;
    for (std::size_t c = 0; c < C; ++c) {
      double& v = mc_.n[i * C + c];
      v = std::max(v + mc_.dn[i * C + c], 0.0);  // clamps rounding only
      total += v;
    }
    if (i < N) {
      n_[i] = total;
      out_vph_[i] = out_[i] / h;
    } else {
      mc_.hov_total[i - N] = total;
    }
  }
  totals_.veh_s_mainline += veh * dt_s_;
  totals_.veh_m += veh_m;
  totals_.veh_s_free_flow += veh_s_ff;
}

void Ctm::multi_class_node(const Node& nd, double t_s) {
  const std::size_t i = static_cast<std::size_t>(nd.index), N = n_.size();
  const std::size_t C = static_cast<std::size_t>(mc_.types);
  const std::size_t ramps = static_cast<std::size_t>(nd.on_end - nd.on_begin);
  const std::size_t K = 2 + ramps, m = 2 + static_cast<std::size_t>(nd.off_end - nd.off_begin);
  const double h = dt_s_ / 3600.0;
  const int hov_up = i > 0 ? mc_.hov_at[i - 1] : -1, hov_down = i < N ? mc_.hov_at[i] : -1;
  const std::size_t up_cell = i > 0 ? i - 1 : 0;
  double* beta = mc_.w_beta.data();  // [slot][type][output]
  auto row = [&](std::size_t k, std::size_t c) { return beta + (k * C + c) * m; };
  // Supplies for the solver (the exit: the last cell's capacity) and for the flows.
  double* supply = mc_.w_supply.data();
  supply[0] = i < N ? recv_[i] : cap_[N - 1];
  supply[1] = hov_down >= 0 ? recv_[N + hov_down] : 0.0;
  for (std::size_t o = 2; o < m; ++o) {
    const double c = off_cap_[nd.off_begin + o - 2];
    supply[o] = std::isfinite(c) ? c : cap_[up_cell];
  }
  // Sending per input slot and type: the slot's sending shared in what its cell or queue holds.
  struct Source {
    double sending = 0, held = 0;
    const double* of_type = nullptr;
  };
  auto source = [&](std::size_t k) {
    if (k == 0 && i == 0) return Source{upstream_queue_, upstream_queue_, mc_.upstream.data()};
    if (k == 0) return Source{send_[i - 1], n_[i - 1], mc_.n.data() + (i - 1) * C};
    if (k == 1 && hov_up < 0) return Source{};
    if (k == 1) {
      const std::size_t cell = N + static_cast<std::size_t>(hov_up);
      return Source{send_[cell], mc_.hov_total[hov_up], mc_.n.data() + cell * C};
    }
    const std::size_t j = static_cast<std::size_t>(nd.on_begin) + k - 2;
    return Source{on_send_[j], queue_[j], mc_.queue.data() + j * C};
  };
  for (std::size_t k = 0; k < K; ++k) {
    const Source src = source(k);
    mc_.w_total[k] = src.sending;
    for (std::size_t c = 0; c < C; ++c) {
      mc_.w_send[k * C + c] = src.sending > 0 && src.held > 0 ? src.sending * src.of_type[c] / src.held : 0.0;
      // Ratios: off-ramps (the cell's own; an on-ramp's exits), the HOV cell, the rest to the
      // general-purpose cell; NaN where unknown.
      double* b = row(k, c);
      std::fill(b, b + m, 0.0);
      if (k < 2) {
        for (std::size_t o = 2; o < m; ++o) b[o] = off_split_[nd.off_begin + o - 2];
      } else {
        const int j = nd.on_begin + static_cast<int>(k) - 2;
        for (int e = exit_begin_[j]; e < exit_begin_[j + 1]; ++e)
          b[2 + exit_off_[e] - nd.off_begin] = exit_split_[e].at(t_s);
      }
      // The lane choice (NaN: unknown, with the general-purpose cell unknown too); without
      // one, vehicles keep to their lane group: `rest` is the output that takes what is left.
      std::size_t rest = 0;
      if (hov_down >= 0) {
        const int q = mc_.choice_of[static_cast<std::size_t>(mc_.slot_begin[i] + static_cast<int>(k)) * C + c];
        if (q >= 0) b[1] = mc_.choice[static_cast<std::size_t>(q)].at(t_s);
        else if (k == 1) rest = 1;
      }
      bool unknown = false;
      double known = 0;
      for (std::size_t o = 0; o < m; ++o) {
        if (o == rest) continue;
        if (std::isnan(b[o])) unknown = true;
        else known += b[o];
      }
      if (known > 1)  // given ratios above 1: scaled to 1 so that vehicles are conserved
        for (std::size_t o = 0; o < m; ++o)
          if (o != rest && !std::isnan(b[o])) b[o] /= known;
      b[rest] = unknown ? kNan : std::max(0.0, 1.0 - std::min(known, 1.0));
    }
  }
  // Known demand per output, then the unknown ratios: general purpose, on-ramps, HOV.
  double* known = mc_.w_known.data();
  std::fill(known, known + m, 0.0);
  for (std::size_t k = 0; k < K; ++k)
    for (std::size_t c = 0; c < C; ++c)
      for (std::size_t o = 0; o < m; ++o)
        if (!std::isnan(row(k, c)[o])) known[o] += mc_.w_send[k * C + c] * row(k, c)[o];
  for (std::size_t n = 0; n < K; ++n) {
    const std::size_t k = n == 0 ? 0 : (n == K - 1 ? 1 : n + 1);
    for (std::size_t c = 0; c < C; ++c) {
      double* b = row(k, c);
      bool unknown = false;
      for (std::size_t o = 0; o < m; ++o) unknown = unknown || std::isnan(b[o]);
      if (unknown)
        solve_unknown_splits(mc_.w_send[k * C + c], span<const double>(supply, m),
                             span<double>(known, m), span<double>(b, m));
    }
  }
  // Overload of every output and the flows.
  for (std::size_t o = 0; o < m; ++o) {
    double d = 0;
    for (std::size_t k = 0; k < K; ++k)
      for (std::size_t c = 0; c < C; ++c) d += mc_.w_send[k * C + c] * row(k, c)[o];
    const double flow_supply = o == 0 ? (i < N ? recv_[i] : kInf)
                               : o == 1 ? supply[1] : off_cap_[nd.off_begin + o - 2];
    mc_.w_ratio[o] = d > flow_supply ? d / flow_supply : 1.0;
  }
  double gp_share[64] = {};
  for (std::size_t k = 0; k < K; ++k) {
    if (!(mc_.w_total[k] > 0)) continue;
    double r = 1.0;
    for (std::size_t o = 0; o < m; ++o) {
      double b = 0;
      for (std::size_t c = 0; c < C; ++c) b += row(k, c)[o];
      if (b > 0) r = std::max(r, mc_.w_ratio[o]);
    }
    for (std::size_t c = 0; c < C; ++c) {
      const double f = mc_.w_send[k * C + c] / r;
      if (!(f > 0)) continue;
      const double* b = row(k, c);
      for (std::size_t o = 0; o < m; ++o) {
        const double g = f * b[o];
        if (o == 0) {
          if (i < N) mc_.dn[i * C + c] += g, in_[i] += g;
          else totals_.exited_end_veh += g;
        } else if (o == 1) {
          if (g > 0) mc_.dn[(N + hov_down) * C + c] += g, in_[N + hov_down] += g;
        } else {
          off_flow_vph_[nd.off_begin + o - 2] += g / h;
          totals_.exited_offramp_veh += g;
          if (k == 0 && o - 2 < 64) gp_share[o - 2] += g;
        }
      }
      if (k == 0) {
        if (i == 0) mc_.upstream[c] -= f;
        else mc_.dn[(i - 1) * C + c] -= f, out_[i - 1] += f;
      } else if (k == 1) {
        mc_.dn[(N + hov_up) * C + c] -= f;
        out_[N + hov_up] += f;
      } else {
        const std::size_t j = static_cast<std::size_t>(nd.on_begin) + k - 2;
        mc_.queue[j * C + c] -= f;
        on_flow_vph_[j] += f / h;
      }
    }
  }
  // The off-ramp ratios applied to the general-purpose cell's outflow (for the observers).
  if (i > 0 && out_[i - 1] > 0)
    for (std::size_t o = 2; o < m; ++o) off_split_[nd.off_begin + o - 2] = gp_share[o - 2] / out_[i - 1];
}

}  // namespace lwrl
