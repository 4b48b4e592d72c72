#pragma once
// Interior-domain painter (paper section IV-A, "Inner domain control"):
// a Godunov LWR road with an on-ramp every `ramp_spacing` cells (one action each, the admitted
// ramp inflow in veh/h) and off-ramps with split ratios; the policy must reproduce a target
// density image rho*(t, x). Observation: densities / rho_jam per cell, then time / horizon.
// Reward: -sum_i ((rho_i - rho*_i) / rho_jam)^2 after each decision.
// Units: mi, h inside the simulator (density veh/mi over all lanes, flow veh/h, speed mph).
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/env.hpp"
#include "core/rng.hpp"
#include "envs/lwr/accidents.hpp"
#include "envs/lwr/godunov.hpp"
#include "envs/lwr/road.hpp"
#include "envs/lwr/time_space.hpp"
#include "envs/painter/target_image.hpp"

namespace lwrl {

struct PainterConfig {
  double length_mi = 6;
  int cells = 30;
  double decision_dt_s = 10;
  int substeps = 2;
  int horizon = 180;           // 30 min, several crossings at 60 mph (6 min each)
  lwr::RoadConfig road = default_road();
  double upstream_inflow_vph = 1500;  // constant demand at the upstream ghost cell
  int ramp_spacing = 3, first_ramp_cell = 1;
  double max_ramp_vph = 3000;         // the action's upper bound per ramp
  int offramp_spacing = 3, first_offramp_cell = 2;  // off-ramps at the cell's downstream end
  double split_ratio = 0.1;
  double initial_density_min = 0.02, initial_density_max = 0.1;  // fractions of rho_jam
  // Target: a built-in pattern or an image file; values in [0, 1] map to densities
  // rho_jam x (target_low + (target_high - target_low) v).
  std::string target_pattern = "pulse";  // pulse | wave | blocks | file
  std::string target_file;
  double target_low = 0.03, target_high = 0.3, target_cycles = 2;
  double reward_scale = 1;
  lwr::AccidentConfig accidents;
  std::string time_space_csv;

  static lwr::RoadConfig default_road();
  static PainterConfig read(const Config& env);
};

class Painter : public Env {
 public:
  explicit Painter(const PainterConfig& cfg);
  const EnvSpec& spec() const override { return spec_; }
  void reset(uint64_t seed, span<float> obs) override;
  StepResult step(span<const float> action, span<float> obs) override;
  TrafficMetrics metrics() const override { return metrics_; }
  span<const double> densities() const override { return godunov_.density(); }

  const PainterConfig& config() const { return cfg_; }
  const lwr::Godunov& godunov() const { return godunov_; }
  // Target densities (veh/mi) after decision k (0-based), one per cell.
  span<const double> target_row(int k) const {
    return span<const double>(target_.data() + static_cast<std::size_t>(k) * cfg_.cells, cfg_.cells);
  }
  const std::vector<int>& ramp_cells() const { return spec_.controlled_cells; }
  // Vehicles admitted so far this episode (upstream boundary + on-ramps).
  double vehicles_in() const { return vehicles_in_; }

 private:
  void observe(span<float> obs) const;
  PainterConfig cfg_;
  EnvSpec spec_;
  lwr::Godunov godunov_;
  lwr::CellParams base_;
  lwr::Accidents accidents_;
  lwr::TimeSpaceRecorder recorder_;
  std::vector<double> target_;  // horizon x cells, veh/mi
  Rng rng_;
  int step_ = 0;
  double vehicles_in_ = 0;
  TrafficMetrics metrics_;
};

}  // namespace lwrl
