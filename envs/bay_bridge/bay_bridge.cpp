#include "envs/bay_bridge/bay_bridge.hpp"
#include "envs/lwr/domain_config.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace lwrl {

namespace {
constexpr double kTwoPi = 6.283185307179586;
}

lwr::RoadConfig BayBridgeConfig::default_road() {
  lwr::RoadConfig r;
  r.shape = lwr::FdShape::triangular;
  r.vf_mph = 60;                // free-flow speed
  r.w_mph = 20;                 // congestion wave speed
  r.rho_jam_veh_per_mi = 1000;  // 200 veh/mi/lane x 5 lanes
  r.capacity_vph = 10000;       // 2000 veh/h/lane x 5 lanes
  r.vf_spread = 0.05;           // "unknown, random" parameters per episode
  r.capacity_spread = 0.05;
  return r;
}

BayBridgeConfig BayBridgeConfig::read(const Config& env) {
  BayBridgeConfig c;
  env.get<std::string>("type", "bay_bridge");  // the registry's key
  lwr::read_domain(env, c, 1);
  c.max_inflow_vph = env.get<double>("max_inflow_vph", c.max_inflow_vph, positive());
  c.arrival_mean_vph = env.get<double>("arrival_mean_vph", c.arrival_mean_vph, non_negative());
  c.arrival_amplitude_vph =
      env.get<double>("arrival_amplitude_vph", c.arrival_amplitude_vph, non_negative());
  c.arrival_period_s = env.get<double>("arrival_period_s", c.arrival_period_s, positive());
  c.arrival_noise_vph = env.get<double>("arrival_noise_vph", c.arrival_noise_vph, non_negative());
  c.initial_queue_min_veh =
      env.get<double>("initial_queue_min_veh", c.initial_queue_min_veh, non_negative());
  c.initial_queue_max_veh = env.get<double>(
      "initial_queue_max_veh", std::max(c.initial_queue_max_veh, c.initial_queue_min_veh),
      at_least(c.initial_queue_min_veh));
  c.initial_density_min = env.get<double>("initial_density_min", c.initial_density_min, between(0, 1));
  c.initial_density_max =
      env.get<double>("initial_density_max", std::max(c.initial_density_max, c.initial_density_min),
                      between(c.initial_density_min, 1));
  c.target_shape = env.choice("target_shape", c.target_shape, {"sine", "step", "constant"});
  c.target_mean = env.get<double>("target_mean", c.target_mean, between(0, 1));
  c.target_amplitude = env.get<double>("target_amplitude", c.target_amplitude, between(0, 1));
  if (c.target_mean + c.target_amplitude > 1 || c.target_mean - c.target_amplitude < 0)
    env.fail("target_amplitude",
             "target_mean +- target_amplitude must stay in [0, 1] (fractions of the critical "
             "density, so that z(t) is reachable in free flow)");
  c.target_period_s = env.get<double>("target_period_s", c.target_period_s, positive());
  c.observe_densities = env.get<bool>("observe_densities", c.observe_densities);
  c.reward_scale = env.get<double>("reward_scale", c.reward_scale, positive());
  c.accidents = lwr::AccidentConfig::read(env.optional_section("accidents"), c.accidents);
  c.time_space_csv = env.get<std::string>("time_space_csv", c.time_space_csv);
  return c;
}

BayBridge::BayBridge(const BayBridgeConfig& cfg)
    : cfg_(cfg),
      godunov_(lwr::make_domain_solver(cfg)),
      accidents_(cfg.accidents),
      recorder_(cfg.time_space_csv) {
  rho_c_ = cfg_.road.nominal().critical_density();
  spec_.name = "bay_bridge";
  const int64_t obs_n = 1 + (cfg_.observe_densities ? cfg_.cells : 0);
  const float rho_hi = static_cast<float>((1 + cfg_.road.rho_jam_spread) * (1 + cfg_.road.cell_spread));
  spec_.observation = Box::uniform({obs_n}, 0.0f, rho_hi);
  spec_.observation.high[0] = 1.0f;
  spec_.action = Box::uniform({1}, 0.0f, static_cast<float>(cfg_.max_inflow_vph));
  spec_.horizon = cfg_.horizon;
  spec_.decision_dt_s = cfg_.decision_dt_s;
}

double BayBridge::target_density(double t_s) const {
  double f = cfg_.target_mean;
  if (cfg_.target_shape == "sine")
    f += cfg_.target_amplitude * std::sin(kTwoPi * t_s / cfg_.target_period_s);
  else if (cfg_.target_shape == "step")
    f += t_s < 0.5 * cfg_.horizon * cfg_.decision_dt_s ? -cfg_.target_amplitude
                                                       : cfg_.target_amplitude;
  return f * rho_c_;
}

void BayBridge::observe(span<float> obs) const {
  obs[0] = static_cast<float>(static_cast<double>(step_) / cfg_.horizon);
  if (cfg_.observe_densities) {
    const auto rho = godunov_.density();
    for (int i = 0; i < cfg_.cells; ++i)
      obs[1 + i] = static_cast<float>(rho[i] / cfg_.road.rho_jam_veh_per_mi);
  }
}

void BayBridge::reset(uint64_t seed, span<float> obs) {
  rng_.reseed(seed);
  cfg_.road.sample(rng_, cfg_.cells, base_);
  godunov_.params() = base_;
  godunov_.params_changed();
  accidents_.reset();
  const double rc = cfg_.road.nominal().critical_density();
  auto rho = godunov_.density();
  for (int i = 0; i < cfg_.cells; ++i)
    rho[i] = rc * rng_.uniform(cfg_.initial_density_min, cfg_.initial_density_max);
  queue_veh_ = rng_.uniform(cfg_.initial_queue_min_veh, cfg_.initial_queue_max_veh);
  step_ = 0;
  metrics_ = TrafficMetrics{};
  metrics_.valid = true;
  metrics_.vehicles_mainline = godunov_.vehicles();
  metrics_.vehicles_queue = queue_veh_;
  recorder_.start(cfg_.horizon);
  observe(obs);
}

StepResult BayBridge::step(span<const float> action, span<float> obs) {
  spec_.action.check_finite(action, "bay_bridge action");
  // Clip into the bounds (veh/h).
  const double u = std::clamp(static_cast<double>(action[0]), 0.0, cfg_.max_inflow_vph);
  const double t0_s = time_s();
  const double arrival_vph =
      std::max(0.0, cfg_.arrival_mean_vph +
                        cfg_.arrival_amplitude_vph * std::sin(kTwoPi * t0_s / cfg_.arrival_period_s) +
                        cfg_.arrival_noise_vph * rng_.normal());
  const double dt_s = cfg_.decision_dt_s / cfg_.substeps, dt_h = dt_s / 3600.0;
  const double dx = godunov_.dx();
  for (int k = 0; k < cfg_.substeps; ++k) {
    if (accidents_.advance(t0_s + k * dt_s, dt_s, cfg_.cells, rng_))
      accidents_.apply(base_, godunov_);
    queue_veh_ += arrival_vph * dt_h;
    // The meter admits at most the action and at most what is queued; the first cell's supply
    // may admit less (the rest stays queued).
    const double demand = std::min(u, queue_veh_ / dt_h);
    const double before = godunov_.vehicles();
    const lwr::StepFlows& f = godunov_.step(demand);
    queue_veh_ = std::max(0.0, queue_veh_ - f.inflow * dt_h);
    // Performance measures (traffic_metrics.hpp): veh.h, veh.mi.
    const auto flux = godunov_.fluxes();
    double vmt_rate = 0;
    for (int i = 0; i < cfg_.cells; ++i) vmt_rate += 0.5 * (flux[i] + flux[i + 1]) * dx;
    metrics_.vht_mainline += 0.5 * (before + godunov_.vehicles()) * dt_h;
    metrics_.vht_queue += queue_veh_ * dt_h;
    metrics_.vmt += vmt_rate * dt_h;
    metrics_.vehicles_out += f.outflow * dt_h;
  }
  ++step_;
  metrics_.duration_h = time_s() / 3600.0;
  metrics_.vehicles_mainline = godunov_.vehicles();
  metrics_.vehicles_queue = queue_veh_;
  metrics_.delay = std::max(0.0, metrics_.vht() - metrics_.vmt / cfg_.road.vf_mph);
  // Reward -(rho(t, L) - z(t))^2 in densities normalised by rho_jam (paper section IV-A).
  const double rj = cfg_.road.rho_jam_veh_per_mi;
  const double e = (godunov_.density()[cfg_.cells - 1] - target_density(time_s())) / rj;
  StepResult r;
  r.reward = -cfg_.reward_scale * e * e;
  r.truncated = step_ >= cfg_.horizon;
  recorder_.record(time_s(), godunov_.density());
  if (r.truncated) recorder_.finish();
  observe(obs);
  return r;
}

}  // namespace lwrl
