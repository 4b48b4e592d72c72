#include "core/torch/tensor_view.hpp"

#include <sstream>

#include "core/error.hpp"

namespace lwrl {

std::string tensors_to_bytes(const std::vector<torch::Tensor>& tensors) {
  std::ostringstream os;
  torch::save(tensors, os);
  return os.str();
}

std::vector<torch::Tensor> tensors_from_bytes(const std::string& bytes, const std::string& what) {
  std::istringstream is(bytes);
  std::vector<torch::Tensor> out;
  try {
    torch::load(out, is);
  } catch (const c10::Error& e) {
    throw InputError(what + ": cannot read tensors: " + e.what_without_backtrace());
  }
  return out;
}

}  // namespace lwrl
