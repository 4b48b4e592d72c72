#pragma once
// The corridor-free observation of the generalist policy (docs/generalist.md): per mainline cell,
// features in units of that cell's own parameters, so that one network reads a corridor of any
// length, lanes and ramps. Written from a Freeway env's state, [cells x kCorridorFeatures]:
//
//   0 valid        1 on a real cell (0 on the padding of a batch of corridors)
//   1 density      n / n_crit (vehicles over the cell's critical vehicles)
//   2 speed        v / v_f on the triangular diagram: 1 in free flow, w (k_jam - k) / (v_f k) above k_c
//   3 capacity     the cell's capacity (all lanes) over the corridor's median cell capacity
//   4 off-ramp     the share of the cell's outflow that leaves by its off-ramps now
//   5 acting       1 where a metered on-ramp merges whose rate the action sets now (the
//                  residual gate may hold a ramp open: then 0)
//   6 queue        log(1 + q / 50 veh), q summed over the cell's metered ramps
//   7 ramp demand  the metered ramps' demand now, in 1000 veh/h
//   8 expert rate  the expert (ALINEA) rate now over the ramp's demand now, clipped to [0, 4]
// Ramp quantities are in vehicles and veh/h rather than in units of the ramp's capacity: the
// capacities of ramps in real files range from a lane's discharge to placeholders of 12000 veh/h.
//   9 inflow       unmetered inflow now (unmetered ramps, merges) over the cell's capacity
//  10 time         time into the control period over its duration (the same on every cell)
#include <cstdint>
#include <vector>

#include "core/span.hpp"

namespace lwrl {

class Freeway;

constexpr int kCorridorFeatures = 11;
constexpr int kValidFeature = 0;
constexpr int kActingFeature = 5;

class CorridorFeatures {
 public:
  explicit CorridorFeatures(const Freeway& env);
  // out: cells x kCorridorFeatures (row-major). expert_rate_vph: one rate per metered ramp (the
  // env's action order), or empty (feature 8 then 0); acting: per metered ramp, whether the
  // action sets its rate now (empty: every metered ramp).
  void write(const Freeway& env, span<const double> expert_rate_vph, span<const uint8_t> acting,
             span<float> out) const;

 private:
  std::vector<double> ncrit_inv_, speed_ratio_, capacity_rel_;
  std::vector<float> metered_flag_;
};

}  // namespace lwrl
