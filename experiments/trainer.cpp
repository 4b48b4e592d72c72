#include "experiments/trainer.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "algos/advantages.hpp"
#include "core/checkpoint.hpp"
#include "core/log.hpp"
#include "core/rng.hpp"
#include "core/episode.hpp"
#include "core/torch/tensor_view.hpp"
#include "experiments/policy_controller.hpp"

namespace lwrl {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
// Episode seeds of iteration k: independent of every earlier iteration (see Sampler).
uint64_t iteration_seed(uint64_t seed, int iteration) {
  uint64_t x = seed * 0x100000001B3ull + static_cast<uint64_t>(iteration);
  return splitmix64(x) >> 16;
}
double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / v.size();
}
}  // namespace

const std::vector<std::string>& Trainer::progress_columns() {
  static const std::vector<std::string> cols = {
      "Iteration", "AverageReturn", "StdReturn", "MaxReturn", "MinReturn", "NumTrajs",
      "AverageEpisodeLength", "EnvSteps", "ItrTime", "Time", "SampleTime", "UpdateTime",
      "StepsPerSecond", "MeanKL", "Entropy", "LossBefore", "LossAfter", "dLoss",
      "ExplainedVariance", "Backtracks", "StepAccepted", "InitialStepSize", "ClipFraction",
      "Epochs", "Penalty", "PenaltyTries", "Regularizer", "VHT", "VMT", "AvgSpeed", "Delay",
      "EvalReturn", "EvalVHT"};
  return cols;
}

Trainer::Trainer(const Experiment& exp, RunDir run, bool resume)
    : exp_(exp), run_(std::move(run)), gen_(at::detail::createCPUGenerator(exp.seed)) {
  torch::set_num_threads(exp.train.torch_threads);
  torch::manual_seed(exp.seed);
  venv_ = std::make_unique<VecEnv>(exp.env_factory, exp.train.num_envs, exp.train.env_threads);
  const EnvSpec& spec = venv_->spec();
  policy_ = GaussianPolicy(exp.policy, spec);
  baseline_ = make_baseline(exp.baseline, spec);
  algo_ = make_algorithm(exp.algo, policy_);
  sampler_ = std::make_unique<Sampler>(*venv_, exp.steps_per_env(spec.horizon));
  const bool have_checkpoint = std::filesystem::exists(run_.checkpoint());
  if (resume && have_checkpoint) {
    load_checkpoint();
    truncate_csv(run_.progress(), static_cast<std::size_t>(next_iteration_));
    log().info("resuming {} at iteration {}", run_.path, next_iteration_);
  } else if (resume) {
    log().warn("--resume: no checkpoint in {}, starting afresh", run_.path);
  }
  atomic_write(run_.config(), exp.resolved_yaml());
  progress_ = std::make_unique<CsvWriter>(run_.progress(), progress_columns(),
                                          resume && have_checkpoint);
}

void Trainer::check_finite(const torch::Tensor& t, const std::string& what) const {
  if (!torch::isfinite(t).all().item<bool>())
    throw TrainingDiverged("iteration " + std::to_string(next_iteration_) + ": " + what +
                           " is not finite (NaN or Inf); training stopped, the last good "
                           "checkpoint is " + run_.checkpoint());
}

ProgressRow Trainer::iterate() {
  const auto t0 = Clock::now();
  Batch batch = sampler_->collect(policy_, gen_, iteration_seed(exp_.seed, next_iteration_));
  const double sample_time = seconds_since(t0);
  check_finite(batch.obs, "an observation");
  check_finite(batch.rewards, "a reward");

  const auto t1 = Clock::now();
  if (exp_.policy.normalize_obs) policy_->update_normalizer(batch.obs);
  UpdateData data;
  data.obs = batch.obs;
  data.actions = batch.actions;
  {
    torch::NoGradGuard g;
    GaussianDist d = policy_->dist(batch.obs);
    data.old_dist = {d.mean.detach(), d.log_std.detach()};
    data.old_log_probs = GaussianPolicyImpl::log_prob(data.old_dist, batch.actions);
  }
  const Advantages adv = compute_advantages(policy_, *baseline_, batch, exp_.algo);
  check_finite(adv.advantages, "an advantage");
  data.advantages = adv.advantages;
  const double entropy = GaussianPolicyImpl::entropy(data.old_dist).mean().item<double>();
  // A non-finite update stops the run before anything is written: the checkpoint on disk is
  // the last good one.
  UpdateStats stats = algo_->update(policy_, data);
  for (const auto& p : policy_->trainable_parameters())
    check_finite(p, "a policy parameter after the " + exp_.algo.name + " update");
  for (const auto& [k, v] : stats)
    check_finite(torch::tensor(v), k);
  const double update_time = seconds_since(t1);

  env_steps_ += batch.env_steps();
  const double itr_time = seconds_since(t0);
  elapsed_s_ += itr_time;
  ProgressRow row(stats.begin(), stats.end());
  const auto& R = batch.episode_returns;
  row["Iteration"] = next_iteration_;
  row["NumTrajs"] = static_cast<double>(R.size());
  if (!R.empty()) {
    const double m = mean_of(R);
    double var = 0, mx = R[0], mn = R[0];
    for (double r : R) { var += (r - m) * (r - m); mx = std::max(mx, r); mn = std::min(mn, r); }
    row["AverageReturn"] = m;
    row["StdReturn"] = std::sqrt(var / R.size());
    row["MaxReturn"] = mx;
    row["MinReturn"] = mn;
    double len = 0;
    for (int l : batch.episode_lengths) len += l;
    row["AverageEpisodeLength"] = len / batch.episode_lengths.size();
  }
  std::vector<double> vht, vmt, speed, delay;
  for (const auto& m : batch.episode_metrics)
    if (m.valid) {
      vht.push_back(m.vht()); vmt.push_back(m.vmt);
      speed.push_back(m.avg_speed_mph()); delay.push_back(m.delay);
    }
  if (!vht.empty()) {
    row["VHT"] = mean_of(vht); row["VMT"] = mean_of(vmt);
    row["AvgSpeed"] = mean_of(speed); row["Delay"] = mean_of(delay);
  }
  row["EnvSteps"] = static_cast<double>(env_steps_);
  row["ItrTime"] = itr_time;
  row["Time"] = elapsed_s_;
  row["SampleTime"] = sample_time;
  row["UpdateTime"] = update_time;
  row["StepsPerSecond"] = batch.env_steps() / sample_time;
  if (!exp_.train.log_timings)
    for (const char* k : {"ItrTime", "Time", "SampleTime", "UpdateTime", "StepsPerSecond"})
      row.erase(k);
  row["Entropy"] = entropy;
  row["ExplainedVariance"] = adv.explained_variance;
  {
    torch::NoGradGuard g;
    row["Regularizer"] = policy_->regularizer().item<double>();
  }
  // The deterministic policy (the mean action) on the first evaluation seed: its learning curve.
  const int every = exp_.train.eval_every;
  if (every > 0 && ((next_iteration_ + 1) % every == 0 || next_iteration_ + 1 == exp_.train.iterations)) {
    if (!eval_env_) eval_env_ = exp_.env_factory();
    PolicyController mean_policy(policy_, "policy");
    const EpisodeResult e = run_episode(*eval_env_, mean_policy, exp_.eval.seed);
    row["EvalReturn"] = e.total_return;
    if (e.metrics.valid) row["EvalVHT"] = e.metrics.vht();
  }
  return row;
}

bool Trainer::run(const std::atomic<bool>* stop,
                  const std::function<void(const ProgressRow&)>& on_iteration) {
  while (next_iteration_ < exp_.train.iterations) {
    if (stop && stop->load()) {
      save_checkpoint();
      return false;
    }
    ProgressRow row = iterate();
    ProgressRow known;
    for (const auto& c : progress_columns())
      if (row.count(c)) known[c] = row[c];
    progress_->row(known);
    ++next_iteration_;
    if (next_iteration_ % exp_.train.checkpoint_every == 0 ||
        next_iteration_ == exp_.train.iterations || (stop && stop->load()))
      save_checkpoint();
    if (on_iteration) on_iteration(row);
  }
  return true;
}

void Trainer::save_checkpoint() const {
  Checkpoint c;
  c.entries["policy"] = policy_to_bytes(const_cast<GaussianPolicy&>(policy_));
  c.entries["baseline"] = baseline_->to_bytes();
  c.entries["algo"] = algo_->state_to_bytes();
  c.entries["generator"] = tensors_to_bytes({gen_.get_state()});
  std::ostringstream meta;
  meta.precision(17);
  meta << "iteration: " << next_iteration_ << "\nenv_steps: " << env_steps_
       << "\nelapsed_s: " << elapsed_s_ << "\nalgo: " << exp_.algo.name << "\n";
  c.entries["meta"] = meta.str();
  c.save(run_.checkpoint());
}

void Trainer::load_checkpoint() {
  const Checkpoint c = Checkpoint::load(run_.checkpoint());
  policy_from_bytes(policy_, c.at("policy"), run_.checkpoint());
  baseline_->from_bytes(c.at("baseline"));
  algo_->state_from_bytes(c.at("algo"));
  const auto gen_state = tensors_from_bytes(c.at("generator"), run_.checkpoint());
  if (gen_state.size() != 1) throw InputError(run_.checkpoint() + ": bad generator state");
  gen_.set_state(gen_state[0]);
  const Config meta = Config::from_string(c.at("meta"), run_.checkpoint() + " (meta)");
  next_iteration_ = meta.require<int>("iteration", at_least(0));
  env_steps_ = meta.require<int64_t>("env_steps", at_least(0));
  elapsed_s_ = meta.require<double>("elapsed_s", non_negative());
  const std::string algo = meta.require<std::string>("algo");
  if (algo != exp_.algo.name)
    throw InputError(run_.checkpoint() + ": checkpoint of algorithm " + algo +
                     ", but the experiment uses " + exp_.algo.name);
}

}  // namespace lwrl
