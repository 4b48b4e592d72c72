#pragma once
// Road parameters of an LWR env read from YAML, with per-episode randomisation (the paper trains
// under "unknown, random, time-varying" parameters, section IV): each parameter is drawn per
// episode uniformly in [value (1 - spread), value (1 + spread)], and each cell then gets an
// extra independent factor in [1 - cell_spread, 1 + cell_spread].
// Units: speeds in mph, density in veh/mi (all lanes), flow in veh/h, lengths in mi.
#include "core/config.hpp"
#include "core/rng.hpp"
#include "envs/lwr/godunov.hpp"

namespace lwrl::lwr {

struct RoadConfig {
  FdShape shape = FdShape::triangular;
  double vf_mph = 60;                 // free-flow speed
  double w_mph = 20;                  // congestion wave speed (triangular)
  double exponent = 2;                // smooth diagram's exponent p
  double rho_jam_veh_per_mi = 1000;   // jam density, all lanes (200 veh/mi/lane x 5)
  double capacity_vph = 0;            // cap on F (0: none, the diagram's own maximum)
  // Randomisation spreads (fractions, 0 = fixed).
  double vf_spread = 0, w_spread = 0, rho_jam_spread = 0, capacity_spread = 0, cell_spread = 0;

  // Reads the keys of `c` (e.g. an env's `road:` section) over `defaults`.
  static RoadConfig read(const Config& c, const RoadConfig& defaults);
  static RoadConfig read(const Config& c);
  FundamentalDiagram nominal() const;  // the diagram without randomisation
  // Largest |F'| over every parameter draw the spreads allow (for the CFL check).
  double max_wave_speed_mph() const;
  // Per-episode parameters for `cells` cells.
  void sample(Rng& rng, int cells, CellParams& out) const;
};

// CFL check of a configuration: throws InputError at `key` of `c` naming dt, dx and the max
// wave speed when dt_s > dx_mi / max_speed_mph.
void check_cfl(const Config& c, const std::string& key, double dt_s, double dx_mi,
               double max_speed_mph);

inline RoadConfig RoadConfig::read(const Config& c) { return read(c, RoadConfig()); }

}  // namespace lwrl::lwr
