#pragma once
// A Scenario with one lane group, for models that have one (the optimal-plan LP, MPC): each
// HOV cell merged into the mainline cell beside it, lanes and capacity summed (the general-
// purpose free-flow speed kept; the jam density lane-weighted, the congestion wave the one it
// implies), vehicle types and lane choices dropped
// (docs/ctm.md, "HOV lanes and vehicle types").
#include <vector>

#include "envs/scenario/scenario.hpp"

namespace lwrl {

// The cell of general-purpose and HOV lanes together (a jam density of 0, the triangular
// default, counts as that cell's C/vf + C/w).
Cell merged_cell(const Cell& general, const std::vector<Cell>& beside);

Scenario with_hov_merged(Scenario s);

}  // namespace lwrl
