// The "bay_bridge" env type (envs/registry.hpp).
#include "envs/bay_bridge/bay_bridge.hpp"
#include "envs/registry.hpp"

namespace lwrl {
namespace {
EnvFactory make_bay_bridge_factory(const Config& env, const std::string&) {
  return factory_of<BayBridge>(BayBridgeConfig::read(env));
}
}  // namespace

LWRL_REGISTER_ENV("bay_bridge", make_bay_bridge_factory);

}  // namespace lwrl
