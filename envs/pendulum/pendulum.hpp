#pragma once
// The inverted pendulum swing-up, with the dynamics, reward and 200-step episodes of
// Gymnasium's Pendulum-v1: an algorithm check with a known scale of good returns
// (about -150 to -200 for a good policy, -1200 or worse for a random one).
#include "core/config.hpp"
#include "core/env.hpp"
#include "core/rng.hpp"

namespace lwrl {

struct PendulumConfig {
  double max_speed = 8.0, max_torque = 2.0, dt = 0.05, g = 10.0, m = 1.0, l = 1.0;
  int horizon = 200;
  static PendulumConfig read(const Config& env);
};

class Pendulum : public Env {
 public:
  explicit Pendulum(const PendulumConfig& cfg = {});
  const EnvSpec& spec() const override { return spec_; }
  void reset(uint64_t seed, span<float> obs) override;
  StepResult step(span<const float> action, span<float> obs) override;
  double theta() const { return theta_; }
  double theta_dot() const { return theta_dot_; }
  void set_state(double theta, double theta_dot) { theta_ = theta; theta_dot_ = theta_dot; }

 private:
  void observe(span<float> obs) const;
  PendulumConfig cfg_;
  EnvSpec spec_;
  Rng rng_;
  double theta_ = 0, theta_dot_ = 0;
  int t_ = 0;
};

}  // namespace lwrl
