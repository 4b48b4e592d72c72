// lwrl train EXP.yaml: trains, writes the run directory, exports policy.pt and compares the
// trained policy with the experiment's expert controllers.
#include <csignal>
#include <iostream>

#include "agents/policies/export.hpp"
#include "core/log.hpp"
#include "experiments/policy_controller.hpp"
#include "experiments/report.hpp"
#include "experiments/trainer.hpp"
#include "tools/lwrl/commands.hpp"
#include "tools/lwrl/progress_bar.hpp"

namespace lwrl::cli {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }

struct TrainArgs {
  std::string experiment, out;
  std::vector<std::string> sets;
  int64_t seed = -1;
  bool resume = false, no_eval = false;
  int eval_episodes = 0;
};

int train(const TrainArgs& a) {
  const Experiment exp = Experiment::load(a.experiment, a.sets, a.seed);
  const RunDir run = make_run_dir(a.out, exp.name, exp.seed);
  log_to_file(run.log());
  log().info("training {} ({}, {} on {}) seed {} -> {}", exp.name, a.experiment, exp.algo.name,
             exp.env_type, exp.seed, run.path);
  Trainer trainer(exp, run, a.resume);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  ProgressBar bar(trainer.iteration(), exp.train.iterations);
  const bool finished = trainer.run(&g_stop, [&](const ProgressRow& r) { bar.update(r); });
  bar.finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!finished) {
    log().warn("interrupted at iteration {}: checkpoint written to {}; continue with --resume",
               trainer.iteration(), run.checkpoint());
    return 130;
  }
  export_policy(trainer.policy(), run.policy());
  log().info("wrote {}", run.policy());
  if (a.no_eval) return 0;
  PolicyController learned(trainer.policy(), exp.name);
  const int episodes = a.eval_episodes > 0 ? a.eval_episodes : exp.eval.episodes;
  const auto evals = evaluate_experiment(exp, {{exp.name, &learned}}, episodes);
  std::cout << write_report(evals, run.path, "eval") << std::flush;
  return 0;
}
}  // namespace

void add_train(CLI::App& app, Action& run) {
  auto args = std::make_shared<TrainArgs>();
  auto* c = app.add_subcommand("train", "Train a policy on an experiment file");
  c->add_option("experiment", args->experiment, "Experiment YAML (experiments/*/*.yaml)")
      ->required()->check(CLI::ExistingFile);
  c->add_option("--set", args->sets, "Override a key: --set algo.step_size=0.02 (repeatable)");
  c->add_option("--seed", args->seed, "Seed (replaces the file's)")->check(CLI::NonNegativeNumber);
  c->add_option("--out", args->out, "Run directory (default runs/<name>/<seed>)");
  c->add_flag("--resume", args->resume, "Continue from the run directory's checkpoint");
  c->add_flag("--no-eval", args->no_eval, "Skip the evaluation against the expert controllers");
  c->add_option("--eval-episodes", args->eval_episodes, "Evaluation episodes (default eval.episodes)")
      ->check(CLI::PositiveNumber);
  c->callback([args, &run] { run = [args] { return train(*args); }; });
}

}  // namespace lwrl::cli
