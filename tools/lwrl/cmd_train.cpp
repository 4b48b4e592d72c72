// lwrl train EXP.yaml: trains, writes the run directory, exports policy.pt and compares the
// trained policy with the experiment's expert controllers. Under mpirun every rank trains its
// share of each batch and rank 0 writes and evaluates.
#include <filesystem>
#include <iostream>
#include <memory>

#include "core/log.hpp"
#include "experiments/policy_controller.hpp"
#include "experiments/report.hpp"
#include "tools/lwrl/commands.hpp"
#include "tools/lwrl/train_run.hpp"

namespace lwrl::cli {

namespace {
struct TrainArgs {
  std::string experiment, out, init;
  std::vector<std::string> sets;
  int64_t seed = -1;
  bool resume = false, no_eval = false;
  int eval_episodes = 0;
};

int train(const TrainArgs& a) {
  dist::Communicator& comm = dist::world();
  std::vector<std::string> sets = a.sets;
  if (!a.init.empty())  // from the working directory
    sets.push_back("train.init=" + std::filesystem::absolute(a.init).lexically_normal().string());
  const Experiment exp = Experiment::load(a.experiment, sets, a.seed);
  const RunDir run = run_dir_for(a.out, exp.name, exp.seed);
  // The clairvoyant bound's LPs (one per evaluation day, each in a child process) are solved
  // on a thread of their own while training runs (rank 0 only, once its log file is set); once
  // training is done the evaluation waits at most eval.optimal.wait_after_training_s for them.
  const int episodes = a.eval_episodes > 0 ? a.eval_episodes : exp.eval.episodes;
  std::unique_ptr<BoundInAdvance> optimal;
  const bool plan_ahead =
      !a.no_eval && comm.is_root() && exp.env_type == "freeway" && optimal_available();
  const auto start_plan = [&] {
    if (plan_ahead)
      optimal = std::make_unique<BoundInAdvance>(
          exp.eval_env_factory, episodes, exp.eval.seed,
          BoundOptions::read(exp.eval.section.optional_section("optimal")));
  };
  std::unique_ptr<Trainer> trainer;
  if (!train_run(exp, run, a.resume, comm, &trainer, start_plan)) {
    optimal.reset();  // stops the bound's LP (its child process is killed)
    return 130;
  }
  if (a.no_eval || !comm.is_root()) return 0;
  PolicyController learned(trainer->policy(), exp.name);
  const auto evals =
      evaluate_experiment(exp, {{exp.name, &learned}}, episodes, true, optimal.get());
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
  c->add_option("--init", args->init,
                "Start from a corridor-set run's weights, e.g. models/generalist (train.init)")
      ->check(CLI::ExistingDirectory);
  c->add_flag("--no-eval", args->no_eval, "Skip the evaluation against the expert controllers");
  c->add_option("--eval-episodes", args->eval_episodes, "Evaluation episodes (default eval.episodes)")
      ->check(CLI::PositiveNumber);
  c->callback([args, &run] { run = [args] { return train(*args); }; });
}

}  // namespace lwrl::cli
