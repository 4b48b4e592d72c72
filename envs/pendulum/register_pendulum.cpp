// The "pendulum" env type (envs/registry.hpp).
#include "envs/pendulum/pendulum.hpp"
#include "envs/registry.hpp"

namespace lwrl {
namespace {
EnvFactory make_pendulum_factory(const Config& env, const std::string&) {
  return factory_of<Pendulum>(PendulumConfig::read(env));
}
}  // namespace

LWRL_REGISTER_ENV("pendulum", make_pendulum_factory);

}  // namespace lwrl
