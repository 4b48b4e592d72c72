#pragma once
// Views of lwrl's contiguous float buffers as tensors, without copies (torch::from_blob).
#include "core/torch/torch_api.hpp"

#include "core/span.hpp"
#include "core/vec_env.hpp"

namespace lwrl {

inline torch::Tensor view_tensor(span<float> x, std::vector<int64_t> shape) {
  return torch::from_blob(x.data(), shape, torch::kFloat32);
}

// The observation batch of a VecEnv as a [N, obs_shape...] tensor (shares memory).
inline torch::Tensor obs_tensor(VecEnv& venv) {
  std::vector<int64_t> shape{venv.num_envs()};
  for (auto d : venv.spec().observation.shape) shape.push_back(d);
  return view_tensor(venv.obs(), shape);
}

// Bytes of a torch::save'd tensor list, and back (checkpoint entries).
std::string tensors_to_bytes(const std::vector<torch::Tensor>& tensors);
std::vector<torch::Tensor> tensors_from_bytes(const std::string& bytes, const std::string& what);

}  // namespace lwrl
