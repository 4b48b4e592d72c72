// lwrl export RUN_DIR: the run's checkpoint as a TorchScript policy.pt.
#include <iostream>

#include "agents/policies/export.hpp"
#include "core/checkpoint.hpp"
#include "experiments/experiment.hpp"
#include "experiments/run_dir.hpp"
#include "tools/lwrl/commands.hpp"

namespace lwrl::cli {

namespace {
struct ExportArgs {
  std::string run_dir, out;
};

int export_cmd(const ExportArgs& a) {
  const RunDir run{a.run_dir};
  const Experiment exp = Experiment::load(run.config());
  const auto env = exp.env_factory();
  GaussianPolicy policy(exp.policy, env->spec());
  policy_from_bytes(policy, Checkpoint::load(run.checkpoint()).at("policy"), run.checkpoint());
  const std::string out = a.out.empty() ? run.policy() : a.out;
  export_policy(policy, out);
  std::cout << "wrote " << out << "\n";
  return 0;
}
}  // namespace

void add_export(CLI::App& app, Action& run) {
  auto a = std::make_shared<ExportArgs>();
  auto* c = app.add_subcommand("export", "Export a run's policy as TorchScript (policy.pt)");
  c->add_option("run_dir", a->run_dir, "Run directory with config.yaml and checkpoint.pt")
      ->required()->check(CLI::ExistingDirectory);
  c->add_option("-o,--out", a->out, "Output file (default RUN_DIR/policy.pt)");
  c->callback([a, &run] { run = [a] { return export_cmd(*a); }; });
}

}  // namespace lwrl::cli
