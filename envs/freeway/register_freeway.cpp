// The "freeway" env type (envs/registry.hpp); the section is read by freeway_section.hpp.
#include "envs/freeway/freeway_section.hpp"
#include "envs/registry.hpp"

namespace lwrl {
namespace {

EnvFactory make_freeway_factory(const Config& env, const std::string& base_dir) {
  const FreewaySection s = read_freeway_section(env, base_dir);
  Freeway probe(s.config, *s.scenario);  // validated once; every env of a VecEnv copies it
  return [cfg = s.config, scenario = s.scenario] { return std::make_unique<Freeway>(cfg, *scenario); };
}

}  // namespace

LWRL_REGISTER_ENV("freeway", make_freeway_factory);

}  // namespace lwrl
