// lwrl bench [filter]: the project's benchmarks (tools/bench.sh: Google Benchmark tables).
#include <sys/wait.h>

#include <cstdlib>

#include "tools/lwrl/commands.hpp"

namespace lwrl::cli {

void add_bench(CLI::App& app, Action& run) {
  auto filter = std::make_shared<std::string>(".");
  auto* c = app.add_subcommand("bench", "Run the benchmarks (simulators, networks, training)");
  c->add_option("filter", *filter, "Regex of benchmark names (default: all)");
  c->callback([filter, &run] {
    run = [filter] {
      const std::string cmd = "bash '" + source_dir() + "/tools/bench.sh' '" + *filter + "'";
      const int status = std::system(cmd.c_str());
      return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
    };
  });
}

}  // namespace lwrl::cli
