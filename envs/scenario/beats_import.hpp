#pragma once
// Import of BeATS-family XML scenarios into a Scenario, re-gridding the
// mainline into cells of about `cell_length_m`.
#include <string>
#include <vector>

#include "envs/scenario/scenario.hpp"

namespace lwrl {

// How the mainline is cut into cells.
//   uniform:  max(ceil(total length / cell_length_m), number of links) equal cells over the
//             whole mainline (on 210E: 167 cells of 198.8 m, the paper's grid), fewer when
//             cells that short would break the CFL condition; a cell takes the lanes and
//             fundamental diagram of the link that covers most of it, a ramp attaches at the
//             cell boundary nearest to its node.
//   per_link: each link cut into round(length / cell_length_m) equal cells (at least 1) with its
//             own lanes and diagram; ramps exactly at link boundaries (on 210E: 138 cells).
enum class BeatsRegrid { uniform, per_link };

// HOV links that run beside the mainline:
//   lane_group: HOV cells of their own beside the mainline cells, with their diagrams, each
//               vehicle type's demand and lane choices (split ratios into the HOV links), as
//               BeATS runs them (docs/ctm.md, "HOV lanes and vehicle types");
//   merged:     merged into the mainline cells (lanes and capacity summed), one vehicle type.
enum class BeatsHov { lane_group, merged };

struct BeatsImportOptions {
  double cell_length_m = 200.0;
  double sim_dt_s = 4.0;
  BeatsRegrid regrid = BeatsRegrid::uniform;
  BeatsHov hov = BeatsHov::lane_group;
  // Where the mainline branches or several chains exist: the link ids it must start / end with
  // (empty: the longest path, beats_topology.hpp).
  std::string mainline_start, mainline_end;
};

// Errors (unreadable or malformed XML, missing links, bad units, not a freeway corridor...)
// are InputError naming the file and the element. Every repair (a split normalised, a default
// diagram, an HOV lane merged, ...) is one "file:line: what was done" line in `warnings` when
// given, else logged as a warning.
Scenario import_beats(const std::string& xml_path, const BeatsImportOptions& options = {},
                      std::vector<std::string>* warnings = nullptr);

}  // namespace lwrl
