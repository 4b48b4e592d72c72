#pragma once
// The keys every Godunov environment shares (the Bay Bridge, the painter): the domain, the
// time stepping and the road. Read into any config struct with these members.
#include "core/config.hpp"
#include "envs/lwr/godunov.hpp"
#include "envs/lwr/road.hpp"

namespace lwrl::lwr {

// Fields: length_mi, cells, decision_dt_s, substeps (Godunov steps per decision), horizon
// (decisions per episode), road (section `road:`); the struct's values are the defaults.
// The CFL condition dt <= dx / max |F'| is checked for the fastest road the spreads allow.
template <class EnvConfig>
void read_domain(const Config& env, EnvConfig& c, int min_cells) {
  c.length_mi = env.get<double>("length_mi", c.length_mi, positive());
  c.cells = env.get<int>("cells", c.cells, at_least(min_cells));
  c.decision_dt_s = env.get<double>("decision_dt_s", c.decision_dt_s, positive());
  c.substeps = env.get<int>("substeps", c.substeps, at_least(1));
  c.horizon = env.get<int>("horizon", c.horizon, at_least(1));
  c.road = RoadConfig::read(env.optional_section("road"), c.road);
  check_cfl(env, "substeps", c.decision_dt_s / c.substeps, c.length_mi / c.cells,
            c.road.max_wave_speed_mph());
}

// The Godunov solver of the domain (units h, mi), the nominal road on every cell.
template <class EnvConfig>
Godunov make_domain_solver(const EnvConfig& c) {
  Godunov g(c.road.shape, c.cells, c.length_mi / c.cells, c.decision_dt_s / c.substeps / 3600.0,
            c.road.exponent);
  g.set_uniform(c.road.nominal());
  check_cfl(g.dt(), g.dx(), c.road.max_wave_speed_mph(), "h, mi, mph");
  return g;
}

}  // namespace lwrl::lwr
