#pragma once
// Env specs shared by the policy tests.
#include "core/env.hpp"

namespace lwrl::testing {

// A small corridor: 20 cells x 3 features, 4 ramps with rates in [100, 900] veh/h.
inline EnvSpec corridor_spec() {
  EnvSpec s;
  s.name = "corridor";
  s.observation = Box::unbounded({20, 3});
  s.action = Box::uniform({4}, 100.f, 900.f);
  s.controlled_cells = {2, 7, 11, 17};
  return s;
}

}  // namespace lwrl::testing
