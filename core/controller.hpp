#pragma once
// A controller: anything that chooses an action for an env (a learned policy, NoRM, ALINEA...).
// Evaluation runs every controller through the same loop (core/episode.hpp).
#include <string>

#include "core/env.hpp"

namespace lwrl {

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  // Called after env.reset(), before the first act(); controllers with memory start afresh.
  virtual void reset(const Env& env) {}
  // Writes spec().act_size() values into `action`. Expert controllers may read the simulator
  // state through `env` (ALINEA reads densities and ramp flows); learned ones use `obs` only.
  virtual void act(const Env& env, span<const float> obs, span<float> action) = 0;
};

}  // namespace lwrl
