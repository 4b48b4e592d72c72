#include "experiments/run_policy.hpp"

#include <filesystem>

#include "agents/controllers/controllers.hpp"
#include "agents/policies/export.hpp"
#include "agents/policies/transfer.hpp"
#include "core/checkpoint.hpp"
#include "core/episode.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "envs/freeway/freeway.hpp"
#include "experiments/generalist.hpp"
#include "experiments/policy_controller.hpp"
#include "experiments/run_dir.hpp"

namespace lwrl {

namespace {
// NoRM that also adds every observation it is shown to running statistics.
class RecordingNoControl : public Controller {
 public:
  explicit RecordingNoControl(const Env& env)
      : norm_(make_controller("norm", Config{}, env)), stats_(env.spec().obs_size()) {}
  std::string name() const override { return "NoRM"; }
  void act(const Env& env, span<const float> obs, span<float> action) override {
    stats_.update(obs, 1);
    norm_->act(env, obs, action);
  }
  const RunningMeanStd& stats() const { return stats_; }

 private:
  std::unique_ptr<Controller> norm_;
  RunningMeanStd stats_;
};
}  // namespace

RunningMeanStd norm_day_obs_stats(const EnvFactory& factory, uint64_t seed) {
  const auto env = factory();
  RecordingNoControl rec(*env);
  run_episode(*env, rec, seed);
  return rec.stats();
}

std::unique_ptr<Controller> load_run_controller(const std::string& run_dir,
                                                const Experiment& target,
                                                const std::string& label) {
  namespace fs = std::filesystem;
  const RunDir run{run_dir};
  if (!fs::exists(run.config()))
    throw InputError(run_dir + ": not a run directory (no config.yaml)");
  if (is_corridor_set_run(run_dir)) {  // a generalist: runs on any freeway corridor as it is
    const auto env = target.eval_env_factory();
    if (dynamic_cast<const Freeway*>(env.get())) return corridor_set_controller(run_dir, *env, label);
  }
  const Experiment source = Experiment::load(run.config());
  const std::string name = label.empty() ? source.name : label;
  const auto src_env = source.env_factory();
  const auto dst_env = target.eval_env_factory();
  if (same_layout(src_env->spec(), dst_env->spec())) {
    if (!fs::exists(run.policy()))
      throw InputError(run_dir + ": no policy.pt in this run directory (run lwrl export first?)");
    return std::make_unique<TorchScriptController>(run.policy(), dst_env->spec(), name);
  }
  if (!fs::exists(run.checkpoint()))
    throw InputError(run_dir + ": no checkpoint.pt, which a transfer to another corridor needs");
  GaussianPolicy policy(source.policy, src_env->spec());
  policy_from_bytes(policy, Checkpoint::load(run.checkpoint()).at("policy"), run.checkpoint());
  const RunningMeanStd stats = norm_day_obs_stats(target.env_factory, target.seed);
  log().info("{}: trained on {} ({} cells, {} ramps), transferred to {} ({} cells, {} ramps)",
             name, src_env->spec().name, src_env->spec().observation.shape[0],
             src_env->spec().act_size(), dst_env->spec().name,
             dst_env->spec().observation.shape[0], dst_env->spec().act_size());
  return std::make_unique<PolicyController>(transfer_policy(policy, dst_env->spec(), stats), name);
}

}  // namespace lwrl
