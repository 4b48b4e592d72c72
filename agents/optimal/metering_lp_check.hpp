#pragma once
// Is the metering LP a relaxation of the CTM on this day? The unmetered CTM trajectory from the
// LP's start state, summed over each LP step and cell group, is put into the LP's inequality
// rows and flow bounds; every row it breaks is a place where the LP forbids what the CTM does
// (an LP whose value lies above NoRM's over-restricts there). The group outflows are taken from
// the conservation rows (the LP's diverge at the group's end is not the CTM's), so
// conservation holds by construction. At the CTM's own step (one cell a group) nothing breaks;
// with cell groups the receiving rows can (docs/optimal_metering.md).
#include <string>
#include <vector>

#include "agents/optimal/metering_lp_detail.hpp"
#include "envs/ctm/ctm.hpp"

namespace lwrl {

struct RowViolation {
  std::string kind;      // e.g. "receiving g3 cells 12-12", "sending g0", "column bound (flow)"
  int steps = 0;         // LP steps in which it breaks
  double total_veh = 0;  // by how much, summed over them
  double max_veh = 0;
  int step = 0;          // where it breaks most
};

// `ctm`: the CTM at the LP's start state (copied, then stepped unmetered over the LP's period).
// Worst kinds first.
std::vector<RowViolation> unmetered_violations(const MeteringProblem& p,
                                               const metering_lp::BuiltLp& b, Ctm ctm);

}  // namespace lwrl
