#pragma once
// Builds environments from an experiment's `env:` section: `type` picks the env, the other
// keys are that env's own configuration (validated when the factory is made).
//
// Each environment registers its type beside its own code (docs/adding_an_environment.md):
//   LWRL_REGISTER_ENV("pendulum", make_pendulum_factory);
// in a registration source that its folder's CMakeLists.txt names with
//   lwrl_register_env(lwrl_pendulum register_pendulum.cpp)
// That helper compiles the source as an object file placed on the link line of every program
// that links lwrl_envs, so the registration is never dropped by the linker.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/env.hpp"

namespace lwrl {

// The env types registered in this program, sorted by name.
std::vector<std::string> env_types();
// `base_dir`: folder of the experiment file, for relative paths (scenarios, target images).
EnvFactory make_env_factory(const Config& env_section, const std::string& base_dir);

// What an env type registers: reads (and validates) its `env:` section and returns the factory.
using EnvFactoryMaker =
    std::function<EnvFactory(const Config& env_section, const std::string& base_dir)>;
// Adds `type` to the registry; returns true. A type registered twice is a programming error
// (std::logic_error, raised while the program starts).
bool register_env(const std::string& type, EnvFactoryMaker make);

// The common factory: validates `cfg` by building one E(cfg) now, then builds a fresh E(cfg)
// on every call.
template <class E, class C>
EnvFactory factory_of(const C& cfg) {
  E probe(cfg);
  return [cfg] { return std::make_unique<E>(cfg); };
}

// A relative path in an experiment file is taken from the experiment file's folder.
std::string relative_to(const std::string& path, const std::string& base_dir);

}  // namespace lwrl

#define LWRL_ENV_CONCAT_(a, b) a##b
#define LWRL_ENV_CONCAT(a, b) LWRL_ENV_CONCAT_(a, b)
// Registers env type `type` (a string) built by `maker` (an EnvFactoryMaker) at program start.
#define LWRL_REGISTER_ENV(type, maker)                                                  \
  [[maybe_unused]] static const bool LWRL_ENV_CONCAT(lwrl_env_registered_, __COUNTER__) = \
      ::lwrl::register_env(type, maker)
