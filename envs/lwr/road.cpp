#include "envs/lwr/road.hpp"

#include <algorithm>
#include <sstream>

namespace lwrl::lwr {

RoadConfig RoadConfig::read(const Config& c, const RoadConfig& d) {
  RoadConfig r = d;
  r.shape = fd_shape_from_name(
      c.choice("diagram", fd_shape_name(d.shape), {"greenshields", "triangular", "smooth"}));
  r.vf_mph = c.get<double>("vf_mph", d.vf_mph, positive());
  r.w_mph = c.get<double>("w_mph", d.w_mph, positive());
  r.exponent = c.get<double>("exponent", d.exponent, at_least(1));
  r.rho_jam_veh_per_mi = c.get<double>("rho_jam_veh_per_mi", d.rho_jam_veh_per_mi, positive());
  r.capacity_vph = c.get<double>("capacity_vph", d.capacity_vph, non_negative());
  Range spread = between(0, 1); spread.hi_open = true;
  r.vf_spread = c.get<double>("vf_spread", d.vf_spread, spread);
  r.w_spread = c.get<double>("w_spread", d.w_spread, spread);
  r.rho_jam_spread = c.get<double>("rho_jam_spread", d.rho_jam_spread, spread);
  r.capacity_spread = c.get<double>("capacity_spread", d.capacity_spread, spread);
  r.cell_spread = c.get<double>("cell_spread", d.cell_spread, spread);
  return r;
}

FundamentalDiagram RoadConfig::nominal() const {
  FundamentalDiagram fd = FundamentalDiagram::greenshields(vf_mph, rho_jam_veh_per_mi);
  if (shape == FdShape::triangular)
    fd = FundamentalDiagram::triangular(vf_mph, w_mph, rho_jam_veh_per_mi);
  if (shape == FdShape::smooth)
    fd = FundamentalDiagram::smooth(vf_mph, rho_jam_veh_per_mi, exponent);
  return capacity_vph > 0 ? fd.with_capacity(capacity_vph) : fd;
}

double RoadConfig::max_wave_speed_mph() const {
  const double cell = 1 + cell_spread;
  const double vf = vf_mph * (1 + vf_spread) * cell, w = w_mph * (1 + w_spread) * cell;
  switch (shape) {
    case FdShape::greenshields: return vf;
    case FdShape::triangular: return std::max(vf, w);
    case FdShape::smooth: return std::max(vf, exponent * vf);
  }
  return vf;
}

void RoadConfig::sample(Rng& rng, int cells, CellParams& out) const {
  auto factor = [&](double spread) { return spread > 0 ? rng.uniform(1 - spread, 1 + spread) : 1.0; };
  const double vf = vf_mph * factor(vf_spread), w = w_mph * factor(w_spread);
  const double rj = rho_jam_veh_per_mi * factor(rho_jam_spread);
  const double cap = capacity_vph > 0 ? capacity_vph * factor(capacity_spread)
                                      : std::numeric_limits<double>::infinity();
  out.vf.resize(cells); out.w.resize(cells); out.rho_jam.resize(cells); out.capacity.resize(cells);
  for (int i = 0; i < cells; ++i) {
    out.vf[i] = vf * factor(cell_spread);
    out.w[i] = w * factor(cell_spread);
    out.rho_jam[i] = rj * factor(cell_spread);
    out.capacity[i] = cap * factor(cell_spread);
  }
}

void check_cfl(const Config& c, const std::string& key, double dt_s, double dx_mi,
               double max_speed_mph) {
  // CFL (Courant-Friedrichs-Lewy): dt <= dx / max |F'|.
  const double dt_h = dt_s / 3600.0;
  if (dt_h * max_speed_mph <= dx_mi * (1 + 1e-12)) return;
  std::ostringstream os;
  os << "CFL condition violated: dt = " << dt_s << " s, dx = " << dx_mi << " mi ("
     << dx_mi * 1609.344 << " m), max wave speed = " << max_speed_mph
     << " mph: need dt <= dx / max wave speed = " << dx_mi / max_speed_mph * 3600.0
     << " s (more substeps, more cells or lower speeds)";
  c.fail(key, os.str());
}

}  // namespace lwrl::lwr
