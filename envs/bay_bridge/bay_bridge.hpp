#pragma once
// Bay Bridge outflow tracking (paper section IV-A, "Highway outflow control"): I-80 W, 5 mi, 20
// Godunov cells, metered at the toll plaza. Vehicles arrive into a queue upstream of the meter
// at a sinusoidal rate plus noise; the action is the admitted inflow rate (veh/h), bounded by
// what is queued and by the first cell's supply. Observation: time / horizon in [0, 1]
// (optionally also densities / rho_jam). Reward: -((rho(t, L) - z(t)) / rho_jam)^2 for the
// prescribed downstream density profile z(t).
// Units: mi, h inside the simulator (density veh/mi over all 5 lanes, flow veh/h, speed mph);
// configuration times in s.
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/env.hpp"
#include "core/rng.hpp"
#include "envs/lwr/accidents.hpp"
#include "envs/lwr/godunov.hpp"
#include "envs/lwr/road.hpp"
#include "envs/lwr/time_space.hpp"

namespace lwrl {

struct BayBridgeConfig {
  double length_mi = 5;
  int cells = 20;
  double decision_dt_s = 10;  // simulated time per decision
  int substeps = 2;           // Godunov steps per decision (dt = 5 s, CFL number 1/3 at 60 mph)
  int horizon = 240;          // 40 min: 8 crossings of the bridge at 60 mph
  lwr::RoadConfig road = default_road();
  double max_inflow_vph = 10000;         // meter's upper bound (the action's high bound)
  // Arrivals a(t) = max(0, mean + amplitude sin(2 pi t / period) + noise N(0, 1)) veh/h.
  double arrival_mean_vph = 7000, arrival_amplitude_vph = 1500, arrival_period_s = 1200,
         arrival_noise_vph = 500;
  double initial_queue_min_veh = 50, initial_queue_max_veh = 400;
  // Initial densities, uniform per cell, as fractions of the critical density.
  double initial_density_min = 0.1, initial_density_max = 0.6;
  // Target z(t) at the downstream end, as fractions of the critical density: "sine" (mean +
  // amplitude sin(2 pi t / period)), "step" (mean - amplitude, then mean + amplitude after half
  // the horizon) or "constant" (mean).
  std::string target_shape = "sine";
  double target_mean = 0.5, target_amplitude = 0.3, target_period_s = 1200;
  bool observe_densities = false;
  double reward_scale = 1;
  lwr::AccidentConfig accidents;
  std::string time_space_csv;  // when set, each episode's time-space diagram is written there

  static lwr::RoadConfig default_road();
  // Reads an experiment's `env:` section (`type` is the registry's; every key has a default).
  static BayBridgeConfig read(const Config& env);
};

class BayBridge : public Env {
 public:
  explicit BayBridge(const BayBridgeConfig& cfg);
  const EnvSpec& spec() const override { return spec_; }
  void reset(uint64_t seed, span<float> obs) override;
  StepResult step(span<const float> action, span<float> obs) override;
  TrafficMetrics metrics() const override { return metrics_; }
  span<const double> densities() const override { return godunov_.density(); }

  const BayBridgeConfig& config() const { return cfg_; }
  const lwr::Godunov& godunov() const { return godunov_; }
  double time_s() const { return step_ * cfg_.decision_dt_s; }
  double queue_veh() const { return queue_veh_; }
  double target_density(double t_s) const;  // z(t), veh/mi
  double critical_density() const { return rho_c_; }
  double rho_jam() const { return cfg_.road.rho_jam_veh_per_mi; }

 private:
  void observe(span<float> obs) const;
  BayBridgeConfig cfg_;
  EnvSpec spec_;
  lwr::Godunov godunov_;
  lwr::CellParams base_;
  lwr::Accidents accidents_;
  lwr::TimeSpaceRecorder recorder_;
  Rng rng_;
  double rho_c_ = 0;
  double queue_veh_ = 0;
  int step_ = 0;
  TrafficMetrics metrics_;
};

}  // namespace lwrl
