// lwrl plot RUN_DIR: the figures of a run (tools/plot.py, matplotlib).
#include <sys/wait.h>

#include <cstdlib>

#include "core/error.hpp"
#include "tools/lwrl/commands.hpp"

namespace lwrl::cli {

namespace {
struct PlotArgs {
  std::vector<std::string> args;
};

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int plot(const PlotArgs& a) {
  std::string cmd = quote(python()) + " " + quote(source_dir() + "/tools/plot.py");
  for (const auto& s : a.args) cmd += " " + quote(s);
  const int status = std::system(cmd.c_str());
  if (status == -1) throw std::runtime_error("cannot run " + python());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  return code;
}
}  // namespace

void add_plot(CLI::App& app, Action& run) {
  auto a = std::make_shared<PlotArgs>();
  auto* c = app.add_subcommand(
      "plot", "Figures of a run: learning curve, time-space diagrams, speed/vehicles/VHT over the "
              "day, comparison bars (tools/plot.py; `lwrl plot -- --help` for its options)");
  // Everything after `plot` goes to plot.py as it is:
  //   RUN_DIR [--out DIR] [--start-hour 12] ...   or   compare DIR... --labels L... --out DIR
  c->prefix_command();
  c->footer("Arguments: RUN_DIR [--out DIR], or: compare RUN_DIR... --labels L... --out DIR "
            "(`lwrl plot --help` shows plot.py's own help)");
  c->set_help_flag();
  c->callback([a, c, &run] {
    a->args = c->remaining();
    if (a->args.empty()) a->args.push_back("--help");
    run = [a] { return plot(*a); };
  });
}

}  // namespace lwrl::cli
