#pragma once
// Import of BeATS XML scenarios (REFERENCE.md item 4) into a Scenario, re-gridding the
// mainline into cells of about `cell_length_m`.
#include <string>

#include "envs/scenario/scenario.hpp"

namespace lwrl {

struct BeatsImportOptions {
  double cell_length_m = 200.0;
  double sim_dt_s = 4.0;
};

// Errors (unreadable or malformed XML, missing links, bad units...) are InputError naming the
// file and the element.
Scenario import_beats(const std::string& xml_path, const BeatsImportOptions& options = {});

}  // namespace lwrl
