#pragma once
// Split ratios at one node of a BeATS network as BeATS applies them:
// per input link, vehicle type and time step, the given ratios are normalised to sum to 1
// (a sum above 1 + kSplitSumTolerance is an error) and the unknown ones (-1, or an output the
// file gives no ratio for) share what is left. BeATS's split-ratio solver gives the unknown
// outputs the remaining flow so as to equalise their demand-to-supply ratios, the rest in
// proportion to their supplies; with no other known demand on them and supplies at their
// free-flow value that is: in proportion to the outputs' capacities, the rule used here (lwrl's
// CTM takes fixed splits, not ones recomputed from the state each step).
#include <map>
#include <string>
#include <vector>

#include "envs/scenario/beats_xml.hpp"

namespace lwrl {

constexpr double kSplitSumTolerance = 0.02;

struct NodeLink {
  std::string id;
  double weight = 1;  // inputs: share of the node's inflow; outputs: capacity (veh/h)
};

struct NodeSplits {
  std::map<std::string, Profile> share;  // per output: inflow-weighted mean over inputs and types
  bool given = false;                    // the file has ratios from one of the inputs
  int unknown_filled = 0;                // values filled (unknowns x steps)
};

// The inputs are the mainline links entering `node` (weights: their lanes); split ratios from
// other inputs are not used. Messages (errors, warnings) name the file and line.
NodeSplits node_splits(const BeatsNetwork& net, const std::string& node,
                       const std::vector<NodeLink>& inputs, const std::vector<NodeLink>& outputs,
                       std::vector<std::string>& warnings);

}  // namespace lwrl
