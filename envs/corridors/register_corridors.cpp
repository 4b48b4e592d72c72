// The "corridors" env type (envs/registry.hpp): a corridor set (corridor_set.hpp).
#include "envs/corridors/corridor_set.hpp"
#include "envs/registry.hpp"

namespace lwrl {
namespace {

EnvFactory make_corridor_set_factory(const Config& env, const std::string& base_dir) {
  // Scenarios are resolved once (FreewaySection shares them); every env copies the config.
  const CorridorSetConfig cfg = CorridorSetConfig::read(env, base_dir);
  return factory_of<CorridorSet>(cfg);
}

}  // namespace

LWRL_REGISTER_ENV("corridors", make_corridor_set_factory);

}  // namespace lwrl
