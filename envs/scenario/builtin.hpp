#pragma once
// Scenarios that ship with lwrl (no external file needed).
#include <string>

#include "envs/scenario/beats_import.hpp"
#include "envs/scenario/scenario.hpp"

namespace lwrl {

// The built-in I-210 East-like corridor "i210e" (33 km, 167 cells of 200 m, 29 metered
// on-ramps); see builtin_i210e.cpp for how it is made.
Scenario builtin_i210e();

// "i210e" -> the built-in scenario; "generated:<seed>" -> generate_corridor(seed) with the
// default options (generator.hpp); "*.yaml"/"*.yml" -> load_scenario_yaml; "*.xml" ->
// import_beats with `beats` (its mainline choice). Relative paths are taken from `base_dir`
// (the experiment file's folder).
Scenario resolve_scenario(const std::string& name_or_path, const std::string& base_dir = ".",
                          const BeatsImportOptions& beats = {});

}  // namespace lwrl
