#pragma once
// Activation functions selectable from the config by name (the paper uses tanh).
#include "core/torch/torch_api.hpp"

#include <string>
#include <vector>

namespace lwrl {

// The names Mlp and Conv1dEncoder accept.
const std::vector<std::string>& activation_names();
// Throws InputError naming `what` when `name` is not one of activation_names().
void check_activation(const std::string& name, const std::string& what);
torch::Tensor apply_activation(const torch::Tensor& x, const std::string& name);
// The TorchScript expression applying `name` to `expr` (for exported policies).
std::string activation_script(const std::string& name, const std::string& expr);

}  // namespace lwrl
