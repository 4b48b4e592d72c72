#pragma once
// The YAML form of a freeway corridor (documented in envs/scenario/README.md).
#include <string>

#include "envs/scenario/scenario.hpp"

namespace lwrl {

// Loads and validates a scenario YAML file; errors are InputError naming file:line and key.
Scenario load_scenario_yaml(const std::string& path);
// Writes `s` in the YAML form that load_scenario_yaml reads back (atomically).
void write_scenario_yaml(const Scenario& s, const std::string& path);

}  // namespace lwrl
