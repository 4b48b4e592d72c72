// The LP's cells, grouped (metering_lp.hpp: group_cells) and each group cut into segments at
// its on-ramps (metering_lp_detail.hpp).
#include <algorithm>
#include <utility>
#include <vector>

#include "agents/optimal/metering_lp_detail.hpp"

namespace lwrl {
namespace metering_lp {

CellFd cell_fd(const Cell& c) {
  const double kc = c.critical_density(), kj = c.jam_density();
  return {c.length_m, c.free_flow_speed_kph, c.capacity_vph_per_lane / (kj - kc),
          c.capacity_vph_per_lane * c.lanes, kj * c.lanes * c.length_m / 1000.0};
}

// Segments: a group is cut at every on-ramp inside it (metering_lp_build.cpp gives each its
// receiving and capacity rows).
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

}  // namespace metering_lp

// Cells joined into groups at least as long as the fastest wave travels in one LP step (CFL).
// A group never spans a change of the lane count (its capacity, the lowest of its cells', would
// otherwise cut the wider part): the corridor is cut into runs of equal lanes, and each run into
// as many groups of near-equal cell counts as its length allows (a run shorter than that joins
// the next). Free-flow and wave speeds are length-weighted harmonic means (the group's travel
// time is the sum of its cells'), jam vehicles the sum.
std::vector<LpCellGroup> group_cells(const Scenario& s, double lp_dt_s) {
  using metering_lp::CellFd;
  using metering_lp::cell_fd;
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

}  // namespace lwrl
