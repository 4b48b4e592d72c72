// resolve_scenario (builtin.hpp): a built-in name, generated:<seed>, a YAML file or a BeATS XML
// file.
#include <cerrno>
#include <cstdlib>
#include <filesystem>

#include "core/error.hpp"
#include "envs/scenario/beats_import.hpp"
#include "envs/scenario/builtin.hpp"
#include "envs/scenario/generator.hpp"
#include "envs/scenario/yaml_io.hpp"

namespace lwrl {

static bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Scenario resolve_scenario(const std::string& name_or_path, const std::string& base_dir,
                          const BeatsImportOptions& beats) {
  if (name_or_path == "i210e") return builtin_i210e();
  const std::string gen = "generated:";
  if (name_or_path.compare(0, gen.size(), gen) == 0) {
    const std::string digits = name_or_path.substr(gen.size());
    errno = 0;
    const unsigned long long seed = std::strtoull(digits.c_str(), nullptr, 10);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || errno)
      throw InputError("scenario \"" + name_or_path + "\": expected generated:<seed> with the "
                       "seed a non-negative integer below 2^64 (generated:7)");
    return generate_corridor(seed);
  }
  std::filesystem::path p(name_or_path);
  if (p.is_relative()) p = std::filesystem::path(base_dir.empty() ? "." : base_dir) / p;
  const std::string path = p.lexically_normal().string();
  if (ends_with(name_or_path, ".yaml") || ends_with(name_or_path, ".yml"))
    return load_scenario_yaml(path);
  if (ends_with(name_or_path, ".xml")) return import_beats(path, beats);
  throw InputError("scenario \"" + name_or_path +
                   "\": expected the built-in name i210e, generated:<seed>, a .yaml/.yml "
                   "scenario file or a BeATS .xml file");
}

}  // namespace lwrl
