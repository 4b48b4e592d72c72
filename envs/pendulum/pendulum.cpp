#include "envs/pendulum/pendulum.hpp"

#include <algorithm>
#include <cmath>

namespace lwrl {

PendulumConfig PendulumConfig::read(const Config& env) {
  PendulumConfig c;
  c.max_speed = env.get("max_speed", c.max_speed, positive());
  c.max_torque = env.get("max_torque", c.max_torque, positive());
  c.dt = env.get("dt", c.dt, positive());
  c.g = env.get("g", c.g, non_negative());
  c.m = env.get("m", c.m, positive());
  c.l = env.get("l", c.l, positive());
  c.horizon = env.get("horizon", c.horizon, at_least(1));
  return c;
}

Pendulum::Pendulum(const PendulumConfig& cfg) : cfg_(cfg) {
  spec_.name = "pendulum";
  const float s = static_cast<float>(cfg.max_speed);
  spec_.observation.shape = {3};
  spec_.observation.low = {-1.f, -1.f, -s};
  spec_.observation.high = {1.f, 1.f, s};
  spec_.action = Box::uniform({1}, static_cast<float>(-cfg.max_torque),
                              static_cast<float>(cfg.max_torque));
  spec_.horizon = cfg.horizon;
  spec_.decision_dt_s = cfg.dt;
}

void Pendulum::observe(span<float> obs) const {
  obs[0] = static_cast<float>(std::cos(theta_));
  obs[1] = static_cast<float>(std::sin(theta_));
  obs[2] = static_cast<float>(theta_dot_);
}

void Pendulum::reset(uint64_t seed, span<float> obs) {
  rng_.reseed(seed);
  theta_ = rng_.uniform(-M_PI, M_PI);
  theta_dot_ = rng_.uniform(-1.0, 1.0);
  t_ = 0;
  observe(obs);
}

// Pendulum-v1: cost = angle^2 + 0.1 thdot^2 + 0.001 u^2 on the state before the update;
// thdot' = thdot + (3g/(2l) sin th + 3/(m l^2) u) dt, clipped; th' = th + thdot' dt.
StepResult Pendulum::step(span<const float> action, span<float> obs) {
  spec_.action.check_finite(action, "pendulum action");
  const double u = std::clamp(static_cast<double>(action[0]), -cfg_.max_torque, cfg_.max_torque);
  const double angle = std::remainder(theta_, 2.0 * M_PI);
  const double cost = angle * angle + 0.1 * theta_dot_ * theta_dot_ + 0.001 * u * u;
  double thdot = theta_dot_ + (3.0 * cfg_.g / (2.0 * cfg_.l) * std::sin(theta_) +
                               3.0 / (cfg_.m * cfg_.l * cfg_.l) * u) * cfg_.dt;
  thdot = std::clamp(thdot, -cfg_.max_speed, cfg_.max_speed);
  theta_ += thdot * cfg_.dt;
  theta_dot_ = thdot;
  ++t_;
  observe(obs);
  StepResult r;
  r.reward = -cost;
  r.truncated = t_ >= cfg_.horizon;
  return r;
}

}  // namespace lwrl
