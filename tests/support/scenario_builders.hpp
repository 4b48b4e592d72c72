#pragma once
// Pieces of hand-built scenarios for the simulator and planner tests.
#include "envs/scenario/scenario.hpp"

namespace lwrl::testing {

// A one-lane cell with a triangular diagram given by capacity, free-flow and congestion speed.
inline Cell triangular_cell(double length_m, double capacity_vph_per_lane, double vf_kph,
                            double w_kph) {
  Cell c;
  c.length_m = length_m;
  c.lanes = 1;
  c.capacity_vph_per_lane = capacity_vph_per_lane;
  c.free_flow_speed_kph = vf_kph;
  c.congestion_speed_kph = w_kph;
  return c;
}

// A profile with one value, held for the whole day.
inline Profile constant_profile(double v) {
  Profile p;
  p.values = {v};
  return p;
}

// The first `cells` cells of a corridor with their ramps (a shorter corridor of the same road).
inline Scenario corridor_head(Scenario s, int cells) {
  s.cells.resize(cells);
  std::vector<OnRamp> on;
  for (const OnRamp& r : s.on_ramps)
    if (r.cell < cells) on.push_back(r);
  std::vector<OffRamp> off;
  for (const OffRamp& r : s.off_ramps)
    if (r.cell < cells) off.push_back(r);
  s.on_ramps = on;
  s.off_ramps = off;
  return s;
}

}  // namespace lwrl::testing
