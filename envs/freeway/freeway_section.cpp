// read_freeway_section (freeway_section.hpp).
#include "envs/freeway/freeway_section.hpp"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "envs/scenario/builtin.hpp"

namespace lwrl {
namespace {

namespace fs = std::filesystem;

// "beats:NAME.xml": $LWRL_BEATS_DIR, else the developers' copy beside the source tree (the
// files never ship with lwrl).
std::string beats_file(const Config& env, const std::string& name) {
  std::vector<std::string> dirs;
  if (const char* d = std::getenv("LWRL_BEATS_DIR")) dirs.push_back(d);
#ifdef LWRL_SOURCE_DIR
  dirs.push_back(std::string(LWRL_SOURCE_DIR) + "/../shared/data/beats");
#endif
  for (const auto& d : dirs)
    if (fs::exists(fs::path(d) / name)) return (fs::path(d) / name).string();
  env.fail("scenario", "BeATS file " + name +
                           " not found: set LWRL_BEATS_DIR to the folder of BeATS scenario "
                           "files");
}

}  // namespace

std::shared_ptr<const Scenario> resolve_freeway_scenario(const Config& env,
                                                         const FreewayConfig& config,
                                                         const std::string& base_dir) {
  const std::string& name = config.scenario;
  const bool beats = name.rfind("beats:", 0) == 0;
  // A relative path is taken from the experiment file's folder (resolve_scenario's base).
  return std::make_shared<const Scenario>(
      resolve_scenario(beats ? beats_file(env, name.substr(6)) : name,
                       base_dir.empty() ? "." : base_dir, config.beats_options()));
}

FreewaySection read_freeway_section(const Config& env, const std::string& base_dir,
                                    const FreewayConfig& defaults) {
  FreewaySection s;
  s.config = FreewayConfig::read(env, defaults);
  s.scenario = resolve_freeway_scenario(env, s.config, base_dir);
  return s;
}

}  // namespace lwrl
