// lwrl: train, evaluate and compare neural controllers for discretized PDEs (freeway traffic).
#include "core/torch/torch_api.hpp"

#include <cstdlib>
#include <iostream>

#include "core/dist/communicator.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "tools/lwrl/commands.hpp"

namespace lwrl::cli {

std::string source_dir() {
  if (const char* d = std::getenv("LWRL_SOURCE_DIR")) return d;
  return LWRL_SOURCE_DIR;
}

std::string python() {
  if (const char* p = std::getenv("LWRL_PYTHON")) return p;
  return "/usr/bin/python3";
}

}  // namespace lwrl::cli

int main(int argc, char** argv) {
  using namespace lwrl;
  dist::Session mpi(&argc, &argv);  // MPI when started by mpirun / srun, else nothing
  CLI::App app{"lwrl: reinforcement learning for the control of discretized PDEs "
               "(LWR / Godunov, Cell Transmission Model) on LibTorch"};
  app.require_subcommand(1);
  std::string level = "info";
  app.add_option("--log-level", level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  cli::Action run;
  cli::add_train(app, run);
  cli::add_sweep(app, run);
  cli::add_eval(app, run);
  cli::add_compare(app, run);
  cli::add_export(app, run);
  cli::add_import(app, run);
  cli::add_plot(app, run);
  cli::add_bench(app, run);
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const auto* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "lwrl: error: unknown command \"" << argv[1] << "\" (expected one of " << names
                << "; see lwrl --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  set_log_level(level);
  torch::set_num_threads(1);
  // Under mpirun only train and sweep use the ranks; any other command runs on rank 0 alone
  // (the other ranks would write the same files).
  if (dist::world().distributed() && !dist::world().is_root() && !app.got_subcommand("train") &&
      !app.got_subcommand("sweep"))
    return 0;
  // A failure on one MPI rank ends every rank (MPI_Abort): none is left waiting.
  try {
    return run();
  } catch (const InputError& e) {
    return dist::fail(std::string("error: ") + e.what(), 2);
  } catch (const c10::Error& e) {
    return dist::fail(std::string("failed: ") + e.what_without_backtrace(), 1);
  } catch (const std::exception& e) {
    return dist::fail(std::string("failed: ") + e.what(), 1);
  }
}
