// Placeholder until the importer lands (same commit series): keeps lwrl_scenario linkable.
#include "envs/scenario/beats_import.hpp"

#include "core/error.hpp"

namespace lwrl {

Scenario import_beats(const std::string& xml_path, const BeatsImportOptions&) {
  throw InputError(xml_path + ": BeATS import is not implemented yet");
}

}  // namespace lwrl
