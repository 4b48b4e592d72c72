#pragma once
// Seeded synthetic freeway corridors (envs/scenario/README.md, "Generated corridors"): the same
// seed always gives the same Scenario, on every platform (core/rng.hpp). Meant for training one
// ramp-metering policy over many corridors, so the days range from free-flowing to heavily
// congested: the demand is scaled so that, without metering, the tightest cell's peak demand is
// `peak_load` times its capacity (below 1: free flow all day; above 1: a queue). A corridor whose
// sources all reach their caps (max_ramp_use, max_mainline_use) first stays at the largest peak
// load it allows (wide roads with busy off-ramps): about a quarter of them for a target of 1.25.
#include <cstdint>
#include <vector>

#include "envs/scenario/scenario.hpp"

namespace lwrl {

// A closed interval [lo, hi] that a parameter is drawn from uniformly.
struct Range {
  double lo = 0, hi = 0;
};

struct GeneratorOptions {
  double sim_dt_s = 4.0;                        // CTM step
  // Mainline.
  Range length_km{5, 25};
  Range cell_length_m{150, 300};                // the minimum is raised to max(vf, w) sim_dt_s (CFL)
  int lanes_min = 2, lanes_max = 6;
  int lane_changes_min = 1, lane_changes_max = 3;  // places where the lane count changes by 1
  double lane_drop_probability = 0.7;           // each change is a drop (else an added lane)
  Range free_flow_speed_kph{95, 115};
  Range capacity_vph_per_lane{1800, 2200};
  Range congestion_speed_kph{18, 32};           // backward wave speed w (triangular diagram)
  Range capacity_drop{0.0, 0.1};
  // Ramps: interchanges every on_ramp_spacing_km, each an on-ramp with (most of the time) an
  // off-ramp 0-2 cells upstream of its merge.
  Range on_ramp_spacing_km{0.8, 3.0};
  double off_ramp_probability = 0.85;
  double metered_probability = 0.85;            // at least one on-ramp is always metered
  double two_lane_ramp_probability = 0.3;
  Range ramp_capacity_vph_per_lane{600, 900};   // ramp capacity = this x lanes (1 or 2)
  Range split{0.03, 0.15};                      // off-ramp split ratio, every value in here
  double profiled_split_probability = 0.5;      // else constant over the day
  // Demand: every source = level x (base + (1 - base) x raised-cosine peak) x (1 +- 3 %).
  std::vector<double> profile_dt_s{300, 900};   // one chosen per corridor
  double day_start_h = 11, day_end_h = 18;      // profiles cover [day_start, day_end)
  Range peak_time_h{13.5, 15.5};                // corridor peak centre; each source +- 20 min
  Range peak_half_width_h{1.0, 2.5};
  Range off_peak_fraction{0.55, 0.8};           // base, relative to the peak level
  Range peak_load{0.85, 1.25};                  // peak demand / capacity of the tightest cell (target)
  Range ramp_use{0.3, 0.8};                     // ramp peak demand / ramp capacity, before scaling
  double max_ramp_use = 0.9;                    // after scaling
  double max_mainline_use = 0.95;               // mainline peak demand / capacity of its first cells
};

// The corridor of `seed` ("generated_<seed>"), day from day_start_h on an empty network.
// InputError when the options are inconsistent (an empty range, lanes_min < 1, ...).
Scenario generate_corridor(uint64_t seed, const GeneratorOptions& options = {});

// The largest peak demand / capacity over the cells and profile steps of `s`, from a free-flow
// sweep (every demand served, off-ramps taking their split): what peak_load sets.
double peak_load(const Scenario& s);

}  // namespace lwrl
