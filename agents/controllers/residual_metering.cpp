// Residual control on ALINEA (residual_metering.hpp).
#include "agents/controllers/residual_metering.hpp"

#include <algorithm>
#include <cmath>

#include "agents/controllers/controllers.hpp"
#include "core/error.hpp"
#include "envs/freeway/freeway.hpp"

namespace lwrl {

ResidualMetering::ResidualMetering(const ResidualOptions& options, const Freeway& env)
    : options_(options) {
  if (options_.control != "residual" && options_.control != "absolute")
    throw InputError("control must be residual or absolute, got " + options_.control);
  if (options_.control == "residual")
    alinea_ = std::make_unique<Alinea>(AlineaOptions{}, env);
  expert_.assign(env.metered_ramps().size(), 0.0);
  buffer_.assign(expert_.size(), 0.f);
}

ResidualMetering::~ResidualMetering() = default;

span<const double> ResidualMetering::expert_rate_vph(const Freeway& env) {
  if (!alinea_) return {};
  alinea_->act(env, {}, buffer_);
  const Box& box = env.spec().action;
  if (options_.gate) acting_.resize(expert_.size());
  for (std::size_t a = 0; a < expert_.size(); ++a) {
    expert_[a] = buffer_[a];
    if (options_.gate) acting_[a] = expert_[a] < box.high[a];
  }
  return expert_;
}

void ResidualMetering::rates(const Freeway& env, span<const float> u, span<float> rate_vph) const {
  const Box& box = env.spec().action;
  for (std::size_t a = 0; a < rate_vph.size(); ++a) {
    const double lo = box.low[a], hi = box.high[a];
    const double ua = std::clamp(static_cast<double>(u[a]),
                                 alinea_ && options_.floor_at_expert ? 0.0 : -1.0, 1.0);
    if (!acting_.empty() && !acting_[a]) {  // the gate: ALINEA leaves it open
      rate_vph[a] = static_cast<float>(hi);
      continue;
    }
    const double r = alinea_ ? expert_[a] + ua * options_.residual_vph
                             : lo + 0.5 * (ua + 1.0) * (hi - lo);
    rate_vph[a] = static_cast<float>(std::clamp(r, lo, hi));
  }
}

}  // namespace lwrl
