// The generalist's per-cell features (corridor_features.hpp; docs/generalist.md).
#include "envs/freeway/corridor_features.hpp"

#include <algorithm>
#include <cmath>

#include "envs/freeway/freeway.hpp"

namespace lwrl {

namespace {
constexpr double kQueueUnit_veh = 50;
constexpr double kDemandUnit_vph = 1000;
constexpr double kMaxRateOverDemand = 4;
}

CorridorFeatures::CorridorFeatures(const Freeway& env) {
  const Scenario& s = env.scenario();
  const Ctm& ctm = env.ctm();
  const std::size_t C = s.cells.size();
  ncrit_inv_.resize(C);
  speed_ratio_.resize(C);
  capacity_rel_.resize(C);
  metered_flag_.assign(C, 0.f);
  std::vector<double> cap(C);
  for (std::size_t i = 0; i < C; ++i) {
    const Cell& c = s.cells[i];
    ncrit_inv_[i] = 1.0 / ctm.critical_vehicles(i);
    speed_ratio_[i] = c.congestion_wave_kph() / c.free_flow_speed_kph;
    cap[i] = c.capacity_vph_per_lane * c.lanes;
  }
  std::vector<double> sorted = cap;
  std::nth_element(sorted.begin(), sorted.begin() + C / 2, sorted.end());
  const double median = sorted[C / 2];
  for (std::size_t i = 0; i < C; ++i) capacity_rel_[i] = cap[i] / median;
  for (int j : env.metered_ramps()) {
    const OnRamp& r = s.on_ramps[j];
    metered_flag_[r.cell] = 1.f;
  }
}

void CorridorFeatures::write(const Freeway& env, span<const double> expert_rate_vph,
                             span<const uint8_t> acting, span<float> out) const {
  const Scenario& s = env.scenario();
  const Ctm& ctm = env.ctm();
  const std::size_t C = ncrit_inv_.size(), F = kCorridorFeatures;
  const span<const double> n = ctm.vehicles(), q = ctm.queues(), factor = ctm.demand_factors();
  const double t = env.time_s();
  const double into = (t - env.config().start_s) / env.config().duration_s;
  for (std::size_t i = 0; i < C; ++i) {
    float* x = &out[i * F];
    const double k = n[i] * ncrit_inv_[i];  // n / n_crit
    const double jam_over_crit = ctm.jam_vehicles(i) * ncrit_inv_[i];
    x[0] = 1.f;
    x[1] = static_cast<float>(k);
    // v / v_f = min(1, w (n_jam - n) / (v_f n)) on the triangular diagram.
    x[2] = static_cast<float>(k <= 1.0 ? 1.0 : speed_ratio_[i] * (jam_over_crit - k) / k);
    x[3] = static_cast<float>(capacity_rel_[i]);
    x[4] = 0.f;
    x[5] = metered_flag_[i];
    x[6] = x[7] = x[8] = x[9] = 0.f;
    x[10] = static_cast<float>(into);
  }
  const span<const double> split = ctm.off_ramp_split();
  for (std::size_t o = 0; o < s.off_ramps.size(); ++o)
    out[static_cast<std::size_t>(s.off_ramps[o].cell) * F + 4] += static_cast<float>(split[o]);
  for (std::size_t j = 0; j < s.on_ramps.size(); ++j) {
    const OnRamp& r = s.on_ramps[j];
    float* x = &out[static_cast<std::size_t>(r.cell) * F];
    const double demand = r.demand_vph.at(t) * factor[1 + j];
    if (r.metered) {
      x[6] += static_cast<float>(q[j] / kQueueUnit_veh);
      x[7] += static_cast<float>(demand / kDemandUnit_vph);
    } else {
      const Cell& c = s.cells[r.cell];
      x[9] += static_cast<float>(demand / (c.capacity_vph_per_lane * c.lanes));
    }
  }
  for (std::size_t i = 0; i < C; ++i) out[i * F + 6] = std::log1p(out[i * F + 6]);
  if (!acting.empty()) {  // a cell acts when one of its metered ramps does
    for (std::size_t i = 0; i < C; ++i) out[i * F + 5] = 0.f;
    for (std::size_t a = 0; a < acting.size(); ++a)
      if (acting[a]) out[static_cast<std::size_t>(s.on_ramps[env.metered_ramps()[a]].cell) * F + 5] = 1.f;
  }
  for (std::size_t a = 0; a < expert_rate_vph.size(); ++a) {  // over the ramp's demand
    const int j = env.metered_ramps()[a];
    const double demand = std::max(s.on_ramps[j].demand_vph.at(t) * factor[1 + j], 60.0);
    float& x8 = out[static_cast<std::size_t>(s.on_ramps[j].cell) * F + 8];
    x8 = static_cast<float>(std::min(expert_rate_vph[a] / demand, kMaxRateOverDemand));
  }
}

}  // namespace lwrl
