#pragma once
// How the generalist's action u in [-1, 1] (one per metered ramp) becomes a metering rate
// (docs/generalist.md, "Do no harm"):
//   residual:  r = clamp(r_ALINEA + u s, r_min, r_max)   (u = 0 is ALINEA; s = residual_vph)
//   absolute:  r = r_min + (u + 1) / 2 (r_max - r_min)
// r_ALINEA is the rate ALINEA (controllers.hpp, the comparisons' settings) sets in the same
// state. The correction is in veh/h, not a share of the rate box: the box's top (the ramp
// capacity) ranges from 900 to 12000 veh/h in real files, and one u must mean the same on every
// ramp. Since ALINEA integrates the measured ramp flow, a lasting u acts as a shift of its
// density set-point by u s / K.
// With `gate` (residual only), a ramp that ALINEA leaves open stays open: where its downstream
// cell is well below the set-point (ALINEA at r_max) or its queue override has opened it, the
// rate is r_max whatever u. The policy then adjusts metering only where ALINEA meters, and a
// free-flowing corridor is never metered (the "do no harm" design).
// With `floor_at_expert` (residual only), u < 0 counts as 0: the rate is never below ALINEA's,
// so the policy only opens ramps that ALINEA holds (a safety filter at deployment).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/span.hpp"

namespace lwrl {

class Alinea;
class Freeway;

struct ResidualOptions {
  std::string control = "residual";  // "residual" | "absolute"
  double residual_vph = 900;  // u = +-1: ALINEA's rate +- about half a ramp lane's discharge
  bool gate = true;
  bool floor_at_expert = false;
};

class ResidualMetering {
 public:
  ResidualMetering(const ResidualOptions& options, const Freeway& env);
  ~ResidualMetering();
  // The expert's rate in the env's state now, per metered ramp (veh/h; empty when absolute).
  span<const double> expert_rate_vph(const Freeway& env);
  // u: one value per metered ramp -> rate_vph (env units). Call expert_rate_vph first.
  void rates(const Freeway& env, span<const float> u, span<float> rate_vph) const;
  // Per metered ramp, whether u sets its rate in the state of the last expert_rate_vph (0 where
  // the gate holds it open); empty without a gate.
  span<const uint8_t> acting() const { return acting_; }

 private:
  ResidualOptions options_;
  std::unique_ptr<Alinea> alinea_;
  std::vector<double> expert_;
  std::vector<float> buffer_;
  std::vector<uint8_t> acting_;
};

}  // namespace lwrl
