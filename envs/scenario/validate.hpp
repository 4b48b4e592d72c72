#pragma once
// Physical sense of a corridor (docs/ctm.md): positive lengths, lanes, capacities
// and speeds, jam density above critical, capacity drop in [0, 1), CFL for the CTM step
// (vf dt <= L and w dt <= L), demands finite and non-negative, splits in [0, 1]. Each check
// returns "" when fine, else a sentence saying what is wrong; the YAML loader and the BeATS
// importer turn it into an InputError located in their own file.
#include <string>

#include "envs/scenario/scenario.hpp"

namespace lwrl {

// Most cells a mainline may have: 20 000 km of 200 m cells. More is a unit mistake (a length
// in mm, a cell length in km) and would exhaust memory before any simulation.
constexpr int kMaxCells = 100000;
// Relative difference allowed between a given congestion_speed_kph and the wave speed its
// jam density implies (rounding in files).
constexpr double kWaveSpeedTolerance = 1e-3;

std::string cell_problem(const Cell& c, double sim_dt_s);
// Every value of `p` finite and in [lo, hi]; `what` names the quantity ("demand", "split").
std::string profile_problem(const Profile& p, double lo, double hi, const std::string& what);
// Orders on_ramps and off_ramps by cell (stable), as Scenario requires.
void sort_ramps_by_cell(Scenario& s);

}  // namespace lwrl
