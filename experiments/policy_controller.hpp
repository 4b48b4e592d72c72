#pragma once
// A trained GaussianPolicy as a Controller: the deterministic mean action, mapped to env units.
#include "agents/policies/gaussian_policy.hpp"
#include "core/controller.hpp"

namespace lwrl {

class PolicyController : public Controller {
 public:
  PolicyController(GaussianPolicy policy, std::string label)
      : policy_(std::move(policy)), label_(std::move(label)) {}
  std::string name() const override { return label_; }
  void act(const Env& env, span<const float> obs, span<float> action) override {
    torch::NoGradGuard g;
    std::vector<int64_t> shape{1};
    for (auto d : env.spec().observation.shape) shape.push_back(d);
    const torch::Tensor o =
        torch::from_blob(const_cast<float*>(obs.data()), shape, torch::kFloat32);
    const torch::Tensor a = policy_->to_env_action(policy_->mean_action(o)).contiguous();
    std::copy(a.data_ptr<float>(), a.data_ptr<float>() + action.size(), action.begin());
  }

 private:
  GaussianPolicy policy_;
  std::string label_;
};

}  // namespace lwrl
