#include "nets/activation.hpp"

#include "core/error.hpp"

namespace lwrl {

const std::vector<std::string>& activation_names() {
  static const std::vector<std::string> names{"tanh", "relu", "elu", "sigmoid"};
  return names;
}

void check_activation(const std::string& name, const std::string& what) {
  for (const auto& n : activation_names())
    if (n == name) return;
  throw InputError(what + ": unknown activation \"" + name +
                   "\" (expected one of tanh, relu, elu, sigmoid)");
}

torch::Tensor apply_activation(const torch::Tensor& x, const std::string& name) {
  if (name == "tanh") return torch::tanh(x);
  if (name == "relu") return torch::relu(x);
  if (name == "elu") return torch::elu(x);
  if (name == "sigmoid") return torch::sigmoid(x);
  throw InputError("unknown activation \"" + name + "\"");
}

std::string activation_script(const std::string& name, const std::string& expr) {
  if (name == "tanh") return "torch.tanh(" + expr + ")";
  if (name == "relu") return "torch.relu(" + expr + ")";
  if (name == "elu") return "torch.elu(" + expr + ")";
  if (name == "sigmoid") return "torch.sigmoid(" + expr + ")";
  throw InputError("unknown activation \"" + name + "\"");
}

}  // namespace lwrl
