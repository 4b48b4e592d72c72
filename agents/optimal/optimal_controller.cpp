#include "agents/optimal/optimal_controller.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "envs/ctm/ctm.hpp"
#include "envs/freeway/freeway.hpp"

namespace lwrl {
namespace {

const Freeway& as_freeway(const Env& env) {
  const auto* f = dynamic_cast<const Freeway*>(&env);
  if (!f) throw InputError("the optimal controller needs the freeway env, got " + env.spec().name);
  return *f;
}

}  // namespace

MeteringProblem metering_problem(const Freeway& env) {
  const FreewayConfig& c = env.config();
  MeteringProblem p;
  p.scenario = env.scenario();
  p.start_s = c.start_s;
  p.duration_s = env.spec().horizon * c.decision_dt_s;
  p.decision_dt_s = c.decision_dt_s;
  p.metered = env.metered_ramps();
  p.r_min_vph.assign(env.spec().action.low.begin(), env.spec().action.low.end());
  p.r_max_vph.assign(env.spec().action.high.begin(), env.spec().action.high.end());
  // The state after the warm-up is the one Freeway::reset reaches on the noise-free day: a
  // noise-free copy of the env is reset, so the planner cannot drift from the env's warm-up.
  FreewayConfig mean_day = c;
  mean_day.demand_noise = 0;
  Freeway day(mean_day, p.scenario);
  std::vector<float> obs(day.spec().obs_size());
  day.reset(0, obs);
  const Ctm& ctm = day.ctm();
  p.vehicles.assign(ctm.vehicles().begin(), ctm.vehicles().end());
  p.queues.assign(ctm.queues().begin(), ctm.queues().end());
  p.upstream_queue = ctm.upstream_queue();
  return p;
}

OptimalController::OptimalController(const Env& env, const MeteringLpOptions& options) {
  const Freeway& f = as_freeway(env);
  plan_ = plan_optimal_metering(metering_problem(f), options);
  start_s_ = f.config().start_s;
  decision_dt_s_ = f.config().decision_dt_s;
}

void OptimalController::act(const Env& env, span<const float> obs, span<float> action) {
  const Freeway& f = as_freeway(env);
  const long d = std::lround((f.time_s() - start_s_) / decision_dt_s_);
  const auto& rates = plan_.rate_vph[std::clamp<long>(d, 0, plan_.rate_vph.size() - 1)];
  if (action.size() != rates.size())
    throw InputError("optimal controller: the plan has " + std::to_string(rates.size()) +
                     " ramps, the env " + std::to_string(action.size()));
  for (std::size_t a = 0; a < rates.size(); ++a) action[a] = static_cast<float>(rates[a]);
}

}  // namespace lwrl
