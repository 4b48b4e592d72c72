#include "envs/painter/painter.hpp"
#include "envs/lwr/domain_config.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace lwrl {

lwr::RoadConfig PainterConfig::default_road() {
  lwr::RoadConfig r;
  r.shape = lwr::FdShape::greenshields;  // smooth and with a wide free-flow branch to paint on
  r.vf_mph = 60;
  r.rho_jam_veh_per_mi = 1000;
  r.vf_spread = 0.05;
  return r;
}

PainterConfig PainterConfig::read(const Config& env) {
  PainterConfig c;
  env.get<std::string>("type", "painter");  // the registry's key
  lwr::read_domain(env, c, 2);
  c.upstream_inflow_vph = env.get<double>("upstream_inflow_vph", c.upstream_inflow_vph, non_negative());
  c.ramp_spacing = env.get<int>("ramp_spacing", c.ramp_spacing, at_least(1));
  c.first_ramp_cell = env.get<int>("first_ramp_cell", c.first_ramp_cell, between(0, c.cells - 1));
  c.max_ramp_vph = env.get<double>("max_ramp_vph", c.max_ramp_vph, positive());
  c.offramp_spacing = env.get<int>("offramp_spacing", c.offramp_spacing, at_least(1));
  c.first_offramp_cell =
      env.get<int>("first_offramp_cell", c.first_offramp_cell, between(0, c.cells - 1));
  Range split = between(0, 1); split.hi_open = true;
  c.split_ratio = env.get<double>("split_ratio", c.split_ratio, split);
  c.initial_density_min = env.get<double>("initial_density_min", c.initial_density_min, between(0, 1));
  c.initial_density_max = env.get<double>(
      "initial_density_max", std::max(c.initial_density_max, c.initial_density_min),
      between(c.initial_density_min, 1));
  std::vector<std::string> patterns = painter::builtin_pattern_names();
  patterns.push_back("file");
  c.target_pattern = env.choice("target_pattern", c.target_pattern, patterns);
  c.target_file = env.get<std::string>("target_file", c.target_file);
  if (c.target_pattern == "file" && c.target_file.empty())
    env.fail("target_file", "target_pattern: file needs target_file (a .pgm or .csv image)");
  c.target_low = env.get<double>("target_low", c.target_low, between(0, 1));
  c.target_high = env.get<double>("target_high", c.target_high, between(0, 1));
  c.target_cycles = env.get<double>("target_cycles", c.target_cycles, positive());
  c.reward_scale = env.get<double>("reward_scale", c.reward_scale, positive());
  c.accidents = lwr::AccidentConfig::read(env.optional_section("accidents"), c.accidents);
  c.time_space_csv = env.get<std::string>("time_space_csv", c.time_space_csv);
  if (c.target_pattern == "file") {
    try {
      painter::load_target_image(c.target_file);  // malformed files fail at configuration time
    } catch (const InputError& e) {
      env.fail("target_file", e.what());
    }
  }
  return c;
}

Painter::Painter(const PainterConfig& cfg)
    : cfg_(cfg),
      godunov_(lwr::make_domain_solver(cfg)),
      accidents_(cfg.accidents),
      recorder_(cfg.time_space_csv) {
  for (int i = cfg_.first_offramp_cell; i < cfg_.cells; i += cfg_.offramp_spacing)
    godunov_.set_split_ratio(i, cfg_.split_ratio);
  spec_.name = "painter";
  for (int i = cfg_.first_ramp_cell; i < cfg_.cells; i += cfg_.ramp_spacing) {
    spec_.controlled_cells.push_back(i);
    godunov_.set_ramp_demand(i, 0.0);
  }
  const int64_t ramps = static_cast<int64_t>(spec_.controlled_cells.size());
  const float rho_hi = static_cast<float>((1 + cfg_.road.rho_jam_spread) * (1 + cfg_.road.cell_spread));
  spec_.observation = Box::uniform({cfg_.cells + 1}, 0.0f, rho_hi);
  spec_.observation.high[cfg_.cells] = 1.0f;
  spec_.action = Box::uniform({ramps}, 0.0f, static_cast<float>(cfg_.max_ramp_vph));
  spec_.horizon = cfg_.horizon;
  spec_.decision_dt_s = cfg_.decision_dt_s;
  // Target image on the (horizon x cells) grid, in veh/mi.
  const painter::TargetImage img =
      cfg_.target_pattern == "file"
          ? painter::resample(painter::load_target_image(cfg_.target_file), cfg_.horizon, cfg_.cells)
          : painter::builtin_pattern(cfg_.target_pattern, cfg_.horizon, cfg_.cells, cfg_.target_cycles);
  const double rj = cfg_.road.rho_jam_veh_per_mi;
  target_.resize(img.values.size());
  for (std::size_t k = 0; k < img.values.size(); ++k)
    target_[k] = rj * (cfg_.target_low + (cfg_.target_high - cfg_.target_low) * img.values[k]);
}

void Painter::observe(span<float> obs) const {
  const auto rho = godunov_.density();
  for (int i = 0; i < cfg_.cells; ++i)
    obs[i] = static_cast<float>(rho[i] / cfg_.road.rho_jam_veh_per_mi);
  obs[cfg_.cells] = static_cast<float>(static_cast<double>(step_) / cfg_.horizon);
}

void Painter::reset(uint64_t seed, span<float> obs) {
  rng_.reseed(seed);
  cfg_.road.sample(rng_, cfg_.cells, base_);
  godunov_.params() = base_;
  godunov_.params_changed();
  accidents_.reset();
  auto rho = godunov_.density();
  const double rj = cfg_.road.rho_jam_veh_per_mi;
  for (int i = 0; i < cfg_.cells; ++i)
    rho[i] = rj * rng_.uniform(cfg_.initial_density_min, cfg_.initial_density_max);
  step_ = 0;
  vehicles_in_ = 0;
  metrics_ = TrafficMetrics{};
  metrics_.valid = true;
  metrics_.vehicles_mainline = godunov_.vehicles();
  recorder_.start(cfg_.horizon);
  observe(obs);
}

StepResult Painter::step(span<const float> action, span<float> obs) {
  spec_.action.check_finite(action, "painter action");
  const auto& ramps = spec_.controlled_cells;
  for (std::size_t j = 0; j < ramps.size(); ++j)  // clipped into [0, max_ramp_vph]
    godunov_.set_ramp_demand(ramps[j], std::clamp(static_cast<double>(action[j]), 0.0, cfg_.max_ramp_vph));
  const double dt_s = cfg_.decision_dt_s / cfg_.substeps, dt_h = dt_s / 3600.0;
  const double t0_s = step_ * cfg_.decision_dt_s, dx = godunov_.dx();
  for (int k = 0; k < cfg_.substeps; ++k) {
    if (accidents_.advance(t0_s + k * dt_s, dt_s, cfg_.cells, rng_))
      accidents_.apply(base_, godunov_);
    const double before = godunov_.vehicles();
    const lwr::StepFlows& f = godunov_.step(cfg_.upstream_inflow_vph);
    const auto flux = godunov_.fluxes();
    double vmt_rate = 0;
    for (int i = 0; i < cfg_.cells; ++i) vmt_rate += 0.5 * (flux[i] + flux[i + 1]) * dx;
    metrics_.vht_mainline += 0.5 * (before + godunov_.vehicles()) * dt_h;
    metrics_.vmt += vmt_rate * dt_h;
    metrics_.vehicles_out += (f.outflow + f.ramp_out) * dt_h;
    vehicles_in_ += (f.inflow + f.ramp_in) * dt_h;
  }
  metrics_.duration_h = (step_ + 1) * cfg_.decision_dt_s / 3600.0;
  metrics_.vehicles_mainline = godunov_.vehicles();
  metrics_.delay = std::max(0.0, metrics_.vht() - metrics_.vmt / cfg_.road.vf_mph);
  // Reward -||rho(t, .) - rho*(t, .)||^2 with densities normalised by rho_jam.
  const auto rho = godunov_.density();
  const auto target = target_row(step_);
  const double rj = cfg_.road.rho_jam_veh_per_mi;
  double sq = 0;
  for (int i = 0; i < cfg_.cells; ++i) {
    const double e = (rho[i] - target[i]) / rj;
    sq += e * e;
  }
  ++step_;
  StepResult r;
  r.reward = -cfg_.reward_scale * sq;
  r.truncated = step_ >= cfg_.horizon;
  recorder_.record(step_ * cfg_.decision_dt_s, rho);
  if (r.truncated) recorder_.finish();
  observe(obs);
  return r;
}

}  // namespace lwrl
