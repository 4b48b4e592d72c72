// The example of docs/adding_an_environment.md, compiled here so that it stays correct: a point
// queue (a vertical queue, as at a toll plaza) discharged by a meter. Vehicles arrive at
// arrival_vph; the action is the discharge rate u (veh/h) in [0, capacity_vph]; over a decision
// of dt seconds the queue becomes q' = max(0, q + (arrival - u) dt / 3600) and the reward is
// minus the vehicle-hours waited, -(q + q') / 2 dt / 3600 when the queue does not empty.
#include <algorithm>

#include "core/rng.hpp"
#include "envs/registry.hpp"

namespace lwrl {
namespace {

struct PointQueueConfig {
  double arrival_vph = 1800, capacity_vph = 2000, decision_dt_s = 60;
  double max_initial_queue_veh = 50;
  int horizon = 60;
  static PointQueueConfig read(const Config& env) {
    PointQueueConfig c;
    c.arrival_vph = env.get("arrival_vph", c.arrival_vph, non_negative());
    c.capacity_vph = env.get("capacity_vph", c.capacity_vph, positive());
    c.decision_dt_s = env.get("decision_dt_s", c.decision_dt_s, positive());
    c.max_initial_queue_veh = env.get("max_initial_queue_veh", c.max_initial_queue_veh,
                                      non_negative());
    c.horizon = env.get("horizon", c.horizon, at_least(1));
    return c;
  }
};

class PointQueue : public Env {
 public:
  explicit PointQueue(const PointQueueConfig& cfg) : cfg_(cfg) {
    spec_.name = "point_queue";
    spec_.observation = Box::unbounded({1});  // the queue, veh
    spec_.action = Box::uniform({1}, 0.f, static_cast<float>(cfg.capacity_vph));
    spec_.horizon = cfg.horizon;
    spec_.decision_dt_s = cfg.decision_dt_s;
  }
  const EnvSpec& spec() const override { return spec_; }
  void reset(uint64_t seed, span<float> obs) override {
    Rng rng(seed);
    queue_veh_ = rng.uniform(0.0, cfg_.max_initial_queue_veh);
    steps_ = 0;
    obs[0] = static_cast<float>(queue_veh_);
  }
  StepResult step(span<const float> action, span<float> obs) override {
    spec_.action.check_finite(action, "point_queue action");
    const double u = std::clamp<double>(action[0], 0.0, cfg_.capacity_vph);
    const double h = cfg_.decision_dt_s / 3600.0;
    const double before = queue_veh_;
    queue_veh_ = std::max(0.0, before + (cfg_.arrival_vph - u) * h);
    obs[0] = static_cast<float>(queue_veh_);
    StepResult r;
    r.reward = -0.5 * (before + queue_veh_) * h;  // trapezoid: exact while the queue is positive
    r.truncated = ++steps_ >= cfg_.horizon;
    return r;
  }

 private:
  PointQueueConfig cfg_;
  EnvSpec spec_;
  double queue_veh_ = 0;
  int steps_ = 0;
};

EnvFactory make_point_queue_factory(const Config& env, const std::string& /*base_dir*/) {
  return factory_of<PointQueue>(PointQueueConfig::read(env));
}

}  // namespace

LWRL_REGISTER_ENV("point_queue", make_point_queue_factory);

}  // namespace lwrl
