#include "envs/scenario/validate.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace lwrl {

static std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string cell_problem(const Cell& c, double sim_dt_s) {
  if (!(c.length_m > 0) || std::isinf(c.length_m))
    return "length_m must be positive and finite, got " + num(c.length_m);
  if (!(c.lanes > 0) || std::isinf(c.lanes))
    return "lanes must be positive and finite, got " + num(c.lanes);
  if (!(c.capacity_vph_per_lane > 0) || std::isinf(c.capacity_vph_per_lane))
    return "capacity_vph_per_lane must be positive and finite, got " +
           num(c.capacity_vph_per_lane);
  if (!(c.free_flow_speed_kph > 0) || std::isinf(c.free_flow_speed_kph))
    return "free_flow_speed_kph must be positive and finite, got " + num(c.free_flow_speed_kph);
  if (!(c.congestion_speed_kph > 0) || std::isinf(c.congestion_speed_kph))
    return "congestion_speed_kph must be positive and finite, got " +
           num(c.congestion_speed_kph);
  if (!(c.jam_density_vpkm_per_lane >= 0) || std::isinf(c.jam_density_vpkm_per_lane))
    return "jam_density_vpkm_per_lane must be 0 (triangular) or positive, got " +
           num(c.jam_density_vpkm_per_lane);
  if (c.jam_density_vpkm_per_lane > 0 && !(c.jam_density() > c.critical_density()))
    return "jam density " + num(c.jam_density()) +
           " veh/km/lane is not above the critical density C/vf = " +
           num(c.critical_density()) + " veh/km/lane";
  if (!(c.capacity_drop >= 0 && c.capacity_drop < 1))
    return "capacity_drop must be a fraction in [0, 1), got " + num(c.capacity_drop);
  // CFL of the CTM (docs/ctm.md): a vehicle or a wave crosses at most one cell a step.
  const double fast_kph = std::max(c.free_flow_speed_kph, c.congestion_speed_kph);
  const double travel_m = fast_kph / 3.6 * sim_dt_s;
  if (travel_m > c.length_m * (1 + 1e-12))
    return "CFL violated: at " + num(fast_kph) + " km/h a vehicle moves " + num(travel_m) +
           " m in sim_dt_s = " + num(sim_dt_s) + " s, more than the cell length " +
           num(c.length_m) + " m (use a smaller sim_dt_s or longer cells)";
  return "";
}

std::string profile_problem(const Profile& p, double lo, double hi, const std::string& what) {
  if (!(p.dt_s > 0) || std::isinf(p.dt_s))
    return what + " profile dt_s must be positive and finite, got " + num(p.dt_s);
  if (!std::isfinite(p.start_s)) return what + " profile start_s must be finite";
  if (p.values.empty()) return what + " profile has no values";
  for (std::size_t k = 0; k < p.values.size(); ++k) {
    const double v = p.values[k];
    if (!std::isfinite(v) || v < lo || v > hi)
      return what + " value " + std::to_string(k) + " is " + num(v) + ", expected " +
             (lo == 0 && std::isinf(hi) ? std::string("a non-negative number")
                                        : "a number in [" + num(lo) + ", " + num(hi) + "]");
  }
  return "";
}

void sort_ramps_by_cell(Scenario& s) {
  std::stable_sort(s.on_ramps.begin(), s.on_ramps.end(),
                   [](const OnRamp& a, const OnRamp& b) { return a.cell < b.cell; });
  std::stable_sort(s.off_ramps.begin(), s.off_ramps.end(),
                   [](const OffRamp& a, const OffRamp& b) { return a.cell < b.cell; });
}

}  // namespace lwrl
