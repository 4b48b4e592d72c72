#pragma once
// A `type: freeway` env section read into its configuration and its resolved scenario: the one
// reading that the freeway env and the corridor-set env (envs/corridors) share. `scenario` is
// "i210e", "generated:<seed>", a path (from the experiment file's folder) or "beats:NAME.xml",
// a file in the folder of BeATS scenario files ($LWRL_BEATS_DIR).
#include <memory>
#include <string>

#include "core/config.hpp"
#include "envs/freeway/freeway.hpp"

namespace lwrl {

struct FreewaySection {
  FreewayConfig config;
  std::shared_ptr<const Scenario> scenario;  // resolved once; every env copies it
};

// InputError (naming the file, line and key) on a bad key or scenario.
// The scenario `config` names, `env` locating the errors.
std::shared_ptr<const Scenario> resolve_freeway_scenario(const Config& env,
                                                         const FreewayConfig& config,
                                                         const std::string& base_dir);
// Keys absent from `env` take the values of `defaults`.
FreewaySection read_freeway_section(const Config& env, const std::string& base_dir,
                                    const FreewayConfig& defaults = FreewayConfig());

}  // namespace lwrl
