// The "painter" env type (envs/registry.hpp); a target image path is taken from the experiment
// file's folder.
#include "envs/painter/painter.hpp"
#include "envs/registry.hpp"

namespace lwrl {
namespace {
EnvFactory make_painter_factory(const Config& env, const std::string& base_dir) {
  PainterConfig cfg = PainterConfig::read(env);
  cfg.target_file = relative_to(cfg.target_file, base_dir);
  return factory_of<Painter>(cfg);
}
}  // namespace

LWRL_REGISTER_ENV("painter", make_painter_factory);

}  // namespace lwrl
