// HOV lanes merged into the mainline (merged_lanes.hpp).
#include "envs/scenario/merged_lanes.hpp"

namespace lwrl {

Cell merged_cell(const Cell& general, const std::vector<Cell>& beside) {
  Cell c = general;
  double lanes = c.lanes, cap = c.capacity_vph_per_lane * c.lanes;
  double jam = c.jam_density_vpkm_per_lane * c.lanes;
  for (const Cell& h : beside) {
    lanes += h.lanes;
    cap += h.capacity_vph_per_lane * h.lanes;
    jam += (h.jam_density_vpkm_per_lane > 0 ? h.jam_density_vpkm_per_lane : c.jam_density_vpkm_per_lane) * h.lanes;
  }
  c.lanes = lanes;
  c.capacity_vph_per_lane = cap / lanes;
  if (c.jam_density_vpkm_per_lane > 0) c.jam_density_vpkm_per_lane = jam / lanes;
  return c;
}

Scenario with_hov_merged(Scenario s) {
  for (const HovCell& h : s.hov_cells) {
    Cell& c = s.cells[static_cast<std::size_t>(h.beside)];
    c = merged_cell(c, {h.cell});
    // One congested wave: the one the merged jam density implies (C / (k_jam - C / vf)).
    if (c.jam_density_vpkm_per_lane > 0) c.congestion_speed_kph = c.congestion_wave_kph();
    if (!s.initial_vehicles.empty()) s.initial_vehicles[static_cast<std::size_t>(h.beside)] += h.initial_vehicles;
  }
  s.hov_cells.clear();
  s.lane_choices.clear();
  s.vehicle_types.clear();
  s.mainline_demand_by_type_vph.clear();
  for (OnRamp& r : s.on_ramps) r.demand_by_type_vph.clear();
  return s;
}

}  // namespace lwrl
