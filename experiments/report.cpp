#include "experiments/report.hpp"

#include <filesystem>

#include "agents/controllers/controllers.hpp"
#include "core/checkpoint.hpp"
#include "core/log.hpp"
#include "experiments/optimal_row.hpp"

namespace lwrl {

std::string display_label(const std::string& name) {
  if (name == "norm") return "NoRM";
  if (name == "alinea") return "ALINEA";
  if (name == "fixed") return "Fixed";
  if (name == "optimal") return "Optimal";
  return name;
}

std::vector<Evaluation> evaluate_experiment(
    const Experiment& exp, const std::vector<std::pair<std::string, Controller*>>& learned,
    int episodes, bool with_optimal, OptimalInAdvance* planned) {
  std::vector<Evaluation> evals;
  const auto env = exp.eval_env_factory();
  for (const auto& name : exp.eval.controllers) {
    auto c = make_controller(name, exp.eval.section.optional_section(name), *env);
    evals.push_back(evaluate(exp.eval_env_factory, *c, episodes, exp.eval.seed));
    evals.back().label = display_label(name);
    log().info("evaluated {} over {} episodes", evals.back().label, episodes);
  }
  if (exp.env_type == "freeway" && with_optimal) {  // the yardstick: the noise-free day's plan
    if (optimal_available()) {
      auto c = planned ? planned->take() : make_optimal_controller(*env);
      evals.push_back(evaluate(exp.eval_env_factory, *c, episodes, exp.eval.seed));
      evals.back().label = display_label("optimal");
      log().info("evaluated Optimal over {} episodes", episodes);
    } else {
      log().warn("{}", optimal_note());
    }
  }
  for (const auto& [label, c] : learned) {
    evals.push_back(evaluate(exp.eval_env_factory, *c, episodes, exp.eval.seed));
    evals.back().label = label;
    log().info("evaluated {} over {} episodes", label, episodes);
  }
  return evals;
}

std::string write_report(const std::vector<Evaluation>& evals, const std::string& dir,
                         const std::string& stem) {
  std::filesystem::create_directories(dir);
  const auto rows = compare(evals);
  write_comparison_csv(rows, dir + "/" + stem + ".csv");
  write_evaluation_traces(evals, dir);
  bool has_optimal = false;
  for (const auto& e : evals) has_optimal |= e.label == display_label("optimal");
  const std::string note = has_optimal ? "\n" + optimal_note() + "\n" : "";
  atomic_write(dir + "/" + stem + ".md", format_markdown(rows) + note);
  return format_table(rows) + note;
}

}  // namespace lwrl
