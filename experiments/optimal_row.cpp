#include "experiments/optimal_row.hpp"

#include "core/error.hpp"
#ifdef LWRL_HAVE_OPTIMAL
#include "agents/optimal/optimal_controller.hpp"
#endif

namespace lwrl {

#ifdef LWRL_HAVE_OPTIMAL
bool optimal_available() { return true; }

std::string optimal_note() {
  return "Optimal: the metering LP's plan with perfect foresight of the noise-free day, "
         "replayed open loop; on noisy evaluation days it is still the plan for the mean "
         "(noise-free) day. Opt% = share of the optimal VHT gain, (NoRM - x) / (NoRM - Optimal).";
}

std::unique_ptr<Controller> make_optimal_controller(const Env& env) {
  return std::make_unique<OptimalController>(env);
}
#else
bool optimal_available() { return false; }

std::string optimal_note() {
  return "No Optimal row: this lwrl was built without COIN-OR CLP (install coinor-libclp-dev "
         "and reconfigure to get the optimal metering plan).";
}

std::unique_ptr<Controller> make_optimal_controller(const Env&) {
  throw InputError("the optimal controller needs COIN-OR CLP, which this lwrl build lacks: "
                   "install coinor-libclp-dev (tools/setup.sh) and reconfigure with CMake");
}
#endif

OptimalInAdvance::OptimalInAdvance(const EnvFactory& make_env) : env_(make_env()) {
  const Env* env = env_.get();
  plan_ = std::async(std::launch::async, [env] { return make_optimal_controller(*env); });
}

std::unique_ptr<Controller> OptimalInAdvance::take() { return plan_.get(); }

}  // namespace lwrl
