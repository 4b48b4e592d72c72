#pragma once
// Builds environments from an experiment's `env:` section: `type` picks the env, the other
// keys are that env's own configuration (validated when the factory is made).
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/env.hpp"

namespace lwrl {

// The env types this build knows.
std::vector<std::string> env_types();
// `base_dir`: folder of the experiment file, for relative paths (scenarios, target images).
EnvFactory make_env_factory(const Config& env_section, const std::string& base_dir);

}  // namespace lwrl
