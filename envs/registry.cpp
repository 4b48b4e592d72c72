#include "envs/registry.hpp"

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "envs/bay_bridge/bay_bridge.hpp"
#include "envs/freeway/freeway.hpp"
#include "envs/painter/painter.hpp"
#include "envs/pendulum/pendulum.hpp"
#include "envs/scenario/builtin.hpp"

namespace lwrl {

namespace fs = std::filesystem;

std::vector<std::string> env_types() { return {"pendulum", "bay_bridge", "painter", "freeway"}; }

namespace {
// A relative path in an experiment file is taken from the experiment file's folder.
std::string relative_to(const std::string& path, const std::string& base_dir) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(base_dir) / path).lexically_normal().string();
}

// "beats:NAME.xml" names a file in the folder of BeATS scenario files: $LWRL_BEATS_DIR, else
// the developers' copy beside the source tree (the files never ship with lwrl).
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

EnvFactory freeway_factory(const Config& env, const std::string& base_dir) {
  FreewayConfig cfg = FreewayConfig::read(env);
  std::string where = cfg.scenario;
  if (where.rfind("beats:", 0) == 0) where = beats_file(env, where.substr(6));
  else if (where != "i210e") where = relative_to(where, base_dir);
  // Resolved (and validated by a first Freeway) once; every env of a VecEnv copies it.
  auto scenario = std::make_shared<const Scenario>(resolve_scenario(where, "."));
  Freeway probe(cfg, *scenario);
  return [cfg, scenario] { return std::make_unique<Freeway>(cfg, *scenario); };
}
}  // namespace

EnvFactory make_env_factory(const Config& env, const std::string& base_dir) {
  const std::string type = env.choice("type", "pendulum", env_types());
  if (type == "pendulum") {
    const auto cfg = PendulumConfig::read(env);
    return [cfg] { return std::make_unique<Pendulum>(cfg); };
  }
  if (type == "bay_bridge") {
    const auto cfg = BayBridgeConfig::read(env);
    BayBridge probe(cfg);
    return [cfg] { return std::make_unique<BayBridge>(cfg); };
  }
  if (type == "painter") {
    auto cfg = PainterConfig::read(env);
    cfg.target_file = relative_to(cfg.target_file, base_dir);
    Painter probe(cfg);
    return [cfg] { return std::make_unique<Painter>(cfg); };
  }
  return freeway_factory(env, base_dir);
}

}  // namespace lwrl
