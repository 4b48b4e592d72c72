#include "envs/scenario/scenario.hpp"

#include <cmath>

namespace lwrl {

double Profile::at(double t_s) const {
  if (values.empty()) return 0.0;
  const double k = std::floor((t_s - start_s) / dt_s);
  if (k <= 0) return values.front();
  const auto i = static_cast<std::size_t>(k);
  return i >= values.size() ? values.back() : values[i];
}

double Cell::jam_density() const {
  if (jam_density_vpkm_per_lane > 0) return jam_density_vpkm_per_lane;
  return capacity_vph_per_lane / free_flow_speed_kph +
         capacity_vph_per_lane / congestion_speed_kph;
}

double Cell::critical_density() const { return capacity_vph_per_lane / free_flow_speed_kph; }

double Cell::congestion_wave_kph() const {
  return capacity_vph_per_lane / (jam_density() - critical_density());
}

std::vector<double> Scenario::hov_initial_vehicles() const {
  std::vector<double> v;
  for (const HovCell& h : hov_cells) v.push_back(h.initial_vehicles);
  return v;
}

double Scenario::length_m() const {
  double l = 0;
  for (const auto& c : cells) l += c.length_m;
  return l;
}

}  // namespace lwrl
