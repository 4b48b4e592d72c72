// Compiles the precompiled torch header once (target lwrl_torch_pch); see cmake/lwrl.cmake.
#include "core/torch/torch_api.hpp"
