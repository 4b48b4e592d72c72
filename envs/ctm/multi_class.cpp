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

#include "envs/ctm/ctm.hpp"
#include "envs/ctm/split_solver.hpp"

namespace lwrl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

}  // namespace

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
    for (std::size_t c = 0; c < C; ++c)
      sum += (mc_.share[src * C + c] = mc_.mix_cursor[src * C + c].at(mc_.mix[src * C + c], t_s));
    for (std::size_t c = 0; c < C; ++c) mc_.share[src * C + c] = sum > 0 ? mc_.share[src * C + c] / sum : 1.0 / C;
  }
  for (std::size_t q = 0; q < mc_.choice.size(); ++q) mc_.choice_now[q] = mc_.choice_cursor[q].at(mc_.choice[q], t_s);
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
    off_split_[j] = mc_.off_cursor[j].at(off_ramps_[j].split, t_s);
    off_flow_vph_[j] = 0;
  }
  for (const Node& nd : special_) {
    if (mc_.plain[static_cast<std::size_t>(nd.index)]) plain_node(static_cast<std::size_t>(nd.index));
    else multi_class_node(nd, t_s);
  }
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
  const int hov_up = i > 0 ? mc_.hov_at[i - 1] : -1, hov_down = i < N ? mc_.hov_at[i] : -1;
  // Inputs present: the general-purpose cell (or the source), its on-ramps, the HOV cell; the
  // order in which their unknown ratios are solved. Outputs: the general-purpose cell (or the
  // exit), the HOV cell when there is one, the off-ramps from `off0`.
  const std::size_t ramps = static_cast<std::size_t>(nd.on_end - nd.on_begin);
  const std::size_t K = 1 + ramps + (hov_up >= 0 ? 1 : 0);
  const std::size_t off0 = hov_down >= 0 ? 2 : 1;
  const std::size_t m = off0 + static_cast<std::size_t>(nd.off_end - nd.off_begin);
  const std::size_t hov_slot = 1 + ramps;  // when hov_up >= 0
  const double h = dt_s_ / 3600.0;
  // Local pointers: the stores below cannot then alias the arrays they read.
  double* const wsend = mc_.w_send.data();
  double* const wratio = mc_.w_ratio.data();
  double* const wtotal = mc_.w_total.data();
  double* const dn = mc_.dn.data();
  double* const in = in_.data();
  double* const out = out_.data();
  double* const off_split = off_split_.data();
  double* const off_flow = off_flow_vph_.data();
  double* const on_flow = on_flow_vph_.data();
  double* const queue_c = mc_.queue.data();
  double* const upstream_c = mc_.upstream.data();
  const double* const send = send_.data();
  const double* const on_send = on_send_.data();
  const double* const recv = recv_.data();
  const double* const off_cap = off_cap_.data();
  const double* const choice_now = mc_.choice_now.data();
  const std::size_t up_cell = i > 0 ? i - 1 : 0;
  double* beta = mc_.w_beta.data();  // [input][type][output]
  auto row = [&](std::size_t k, std::size_t c) { return beta + (k * C + c) * m; };
  double* supply = mc_.w_supply.data();
  supply[0] = i < N ? recv[i] : cap_[N - 1];  // the exit: the last cell's capacity (solver)
  if (hov_down >= 0) supply[1] = recv[N + hov_down];
  for (std::size_t o = off0; o < m; ++o) {
    const double c = off_cap[nd.off_begin + o - off0];
    supply[o] = std::isfinite(c) ? c : cap_[up_cell];
  }
  // Per input: its sending shared in what its cell or queue holds, and its ratios (NaN where
  // unknown): the off-ramps' (an on-ramp's exits), the lane choice, and `rest`, the output that
  // takes what is left (without a lane choice, vehicles keep to their lane group).
  bool any_unknown = false;
  for (std::size_t k = 0; k < K; ++k) {
    double sending = 0, held = 0;
    const double* of_type = nullptr;
    int slot = 0;  // the lane-choice slot
    int ramp = -1;
    if (k == 0) {
      if (i == 0) sending = held = upstream_queue_, of_type = mc_.upstream.data();
      else sending = send[i - 1], held = n_[i - 1], of_type = mc_.n.data() + (i - 1) * C;
    } else if (k == hov_slot && hov_up >= 0) {
      const std::size_t cell = N + static_cast<std::size_t>(hov_up);
      sending = send[cell], held = mc_.hov_total[hov_up], of_type = mc_.n.data() + cell * C;
      slot = 1;
    } else {
      ramp = nd.on_begin + static_cast<int>(k) - 1;
      sending = on_send[ramp], held = queue_[ramp], of_type = mc_.queue.data() + ramp * C;
      slot = 2 + static_cast<int>(k) - 1;
    }
    wtotal[k] = sending;
    const int* choice = mc_.choice_of.data() + static_cast<std::size_t>(mc_.slot_begin[i] + slot) * C;
    for (std::size_t c = 0; c < C; ++c) {
      wsend[k * C + c] = sending > 0 && held > 0 ? sending * of_type[c] / held : 0.0;
      double* b = row(k, c);
      for (std::size_t o = 0; o < off0; ++o) b[o] = 0;
      if (ramp < 0) {
        for (std::size_t o = off0; o < m; ++o) b[o] = off_split[nd.off_begin + o - off0];
      } else {
        for (std::size_t o = off0; o < m; ++o) b[o] = 0;
        for (int e = exit_begin_[ramp]; e < exit_begin_[ramp + 1]; ++e)
          b[off0 + exit_off_[e] - nd.off_begin] = mc_.exit_cursor[e].at(exit_split_[e], t_s);
      }
      std::size_t rest = 0;
      if (hov_down >= 0) {
        if (choice[c] >= 0) b[1] = choice_now[static_cast<std::size_t>(choice[c])];
        else if (slot == 1) rest = 1;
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
      any_unknown = any_unknown || unknown;
    }
  }
  // Known demand per output, then the unknown ratios: general purpose, on-ramps, HOV.
  if (any_unknown) {
    double* known = mc_.w_known.data();
    std::fill(known, known + m, 0.0);
    for (std::size_t q = 0; q < K * C; ++q) {
      const double* b = beta + q * m;
      for (std::size_t o = 0; o < m; ++o)
        if (!std::isnan(b[o])) known[o] += wsend[q] * b[o];
    }
    for (std::size_t q = 0; q < K * C; ++q) {
      double* b = beta + q * m;
      bool unknown = false;
      for (std::size_t o = 0; o < m; ++o) unknown = unknown || std::isnan(b[o]);
      if (unknown)
        solve_unknown_splits(wsend[q], span<const double>(supply, m), span<double>(known, m),
                             span<double>(b, m));
    }
  }
  // Overload of every output (the exit has unlimited supply) and the flows.
  for (std::size_t o = 0; o < m; ++o) {
    double d = 0;
    for (std::size_t q = 0; q < K * C; ++q) d += wsend[q] * beta[q * m + o];
    const double flow_supply = o == 0 ? (i < N ? recv[i] : kInf) : o < off0 ? supply[1] : off_cap[nd.off_begin + o - off0];
    wratio[o] = d > flow_supply ? d / flow_supply : 1.0;
  }
  double gp_out = 0;
  for (std::size_t k = 0; k < K; ++k) {
    if (!(wtotal[k] > 0)) continue;
    double r = 1.0;
    for (std::size_t o = 0; o < m; ++o) {
      double b = 0;
      for (std::size_t c = 0; c < C; ++c) b += row(k, c)[o];
      if (b > 0) r = std::max(r, wratio[o]);
    }
    for (std::size_t c = 0; c < C; ++c) {
      const double f = wsend[k * C + c] / r;
      if (!(f > 0)) continue;
      const double* b = row(k, c);
      const double g0 = f * b[0];
      if (i < N) dn[i * C + c] += g0, in[i] += g0;
      else totals_.exited_end_veh += g0;
      if (hov_down >= 0 && b[1] > 0) {
        const std::size_t cell = N + static_cast<std::size_t>(hov_down);
        dn[cell * C + c] += f * b[1];
        in[cell] += f * b[1];
      }
      for (std::size_t o = off0; o < m; ++o) {
        const double g = f * b[o];
        off_flow[nd.off_begin + o - off0] += g / h;
        totals_.exited_offramp_veh += g;
      }
      if (k == 0) {
        if (i == 0) upstream_c[c] -= f;
        else dn[(i - 1) * C + c] -= f, out[i - 1] += f;
        gp_out += f;
      } else if (k == hov_slot && hov_up >= 0) {
        const std::size_t cell = N + static_cast<std::size_t>(hov_up);
        dn[cell * C + c] -= f;
        out[cell] += f;
      } else {
        const std::size_t j = static_cast<std::size_t>(nd.on_begin) + k - 1;
        queue_c[j * C + c] -= f;
        on_flow[j] += f / h;
      }
    }
  }
  // The off-ramp ratios applied to the general-purpose cell's flow (for the observers).
  if (gp_out > 0)
    for (std::size_t o = off0; o < m; ++o) {
      double g = 0;
      for (std::size_t c = 0; c < C; ++c) g += wsend[c] * row(0, c)[o];
      off_split[nd.off_begin + o - off0] = g / (wtotal[0] > 0 ? wtotal[0] : 1.0);
    }
}

// A node inside the lane groups (no ramp, no lane choice): each lane group passes
// min(S, R) on, every type in its share; an HOV lane that ends joins the general-purpose cell
// (both inputs then share its supply in proportion to their sendings).
void Ctm::plain_node(std::size_t i) {
  const std::size_t N = n_.size(), C = static_cast<std::size_t>(mc_.types);
  const int hov_up = mc_.hov_at[i - 1], hov_down = mc_.hov_at[i];
  auto move = [&](std::size_t from, std::size_t to, double f, double held) {
    if (!(f > 0) || !(held > 0)) return;
    out_[from] += f;
    in_[to] += f;
    for (std::size_t c = 0; c < C; ++c) {
      const double g = f * mc_.n[from * C + c] / held;
      mc_.dn[from * C + c] -= g;
      mc_.dn[to * C + c] += g;
    }
  };
  const double s_gp = send_[i - 1];
  if (hov_up >= 0 && hov_down < 0) {  // the HOV lane ends: both into cell i
    const std::size_t h = N + static_cast<std::size_t>(hov_up);
    const double d = s_gp + send_[h], r = d > recv_[i] ? d / recv_[i] : 1.0;
    move(i - 1, i, s_gp / r, n_[i - 1]);
    move(h, i, send_[h] / r, mc_.hov_total[static_cast<std::size_t>(hov_up)]);
    return;
  }
  move(i - 1, i, std::min(s_gp, recv_[i]), n_[i - 1]);
  if (hov_up >= 0) {
    const std::size_t h = N + static_cast<std::size_t>(hov_up), g = N + static_cast<std::size_t>(hov_down);
    move(h, g, std::min(send_[h], recv_[g]), mc_.hov_total[static_cast<std::size_t>(hov_up)]);
  }
}

}  // namespace lwrl
