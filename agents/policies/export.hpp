#pragma once
// TorchScript export of a trained GaussianPolicy (normalisation included) to `policy.pt`, and a
// Controller that runs such a file with no training code involved (docs/architecture.md).
// The exported module's forward(obs [B, obs_shape...]) returns the deterministic action [B, A]
// in the env's units, clipped to the action box; it also carries the attributes
// `obs_shape` (int list), `act_size` (int) and `lwrl_policy_version` (int).
#include <torch/script.h>

#include <string>
#include <vector>

#include "agents/policies/gaussian_policy.hpp"
#include "core/controller.hpp"

namespace lwrl {

// The TorchScript module of `p` (weights copied, detached).
torch::jit::Module export_module(GaussianPolicy& p);
// Writes export_module(p) to `path` (atomically: a temporary file renamed over `path`).
void export_policy(GaussianPolicy& p, const std::string& path);

class TorchScriptController : public Controller {
 public:
  // Loads `path` and checks it against `spec`: InputError naming the file when it is not a
  // TorchScript module, when its recorded observation shape differs from the env's, or when a
  // trial forward on a zero observation fails or gives the wrong number of actions.
  TorchScriptController(const std::string& path, const EnvSpec& spec, std::string name = "");
  std::string name() const override { return name_; }
  // forward(obs [1, obs_shape...]) -> the action in env units.
  void act(const Env& env, span<const float> obs, span<float> action) override;
  // The same for a batch [B, obs_shape...] -> [B, A].
  torch::Tensor forward(const torch::Tensor& obs);

 private:
  torch::jit::Module module_;
  EnvSpec spec_;
  std::string path_, name_;
  std::vector<int64_t> in_shape_;
};

}  // namespace lwrl
