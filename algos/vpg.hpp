#pragma once
// Vanilla policy gradient (REINFORCE with a baseline, Williams 1992): one full-batch Adam step on
// -mean(log pi(a|s) A) + regulariser (docs/algorithms.md).
#include "algos/algorithm.hpp"

namespace lwrl {

class Vpg : public Algorithm {
 public:
  Vpg(const AlgoConfig& cfg, GaussianPolicy& policy);
  UpdateStats update(GaussianPolicy& policy, const UpdateData& data) override;
  std::string state_to_bytes() override { return optimizer_to_bytes(adam_); }
  void state_from_bytes(const std::string& b) override { optimizer_from_bytes(adam_, b); }

 private:
  torch::optim::Adam adam_;
};

}  // namespace lwrl
