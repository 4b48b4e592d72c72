#include "envs/registry.hpp"

#include <filesystem>
#include <map>
#include <stdexcept>

namespace lwrl {

namespace fs = std::filesystem;

namespace {
// Filled by the registrations while the program starts (a function-local static, so it exists
// before the first registration whatever the order in which objects are initialised).
std::map<std::string, EnvFactoryMaker>& makers() {
  static std::map<std::string, EnvFactoryMaker> m;
  return m;
}
}  // namespace

bool register_env(const std::string& type, EnvFactoryMaker make) {
  if (type.empty() || !make) throw std::logic_error("register_env: empty env type or maker");
  if (!makers().emplace(type, std::move(make)).second)
    throw std::logic_error("env type '" + type + "' is registered twice");
  return true;
}

std::vector<std::string> env_types() {
  std::vector<std::string> names;
  for (const auto& [name, make] : makers()) names.push_back(name);
  return names;
}

std::string relative_to(const std::string& path, const std::string& base_dir) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(base_dir) / path).lexically_normal().string();
}

EnvFactory make_env_factory(const Config& env, const std::string& base_dir) {
  const std::string type = env.choice("type", "pendulum", env_types());
  return makers().at(type)(env, base_dir);
}

}  // namespace lwrl
