#pragma once
// The lwrl command's subcommands; each file cmd_<name>.cpp adds one to the CLI11 app.
// Exit codes: 0 ok, 2 bad input (the message names file and key), 1 runtime failure.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace lwrl::cli {

using Action = std::function<int()>;

// Each registers its subcommand and stores the action to run when it was chosen.
void add_train(CLI::App& app, Action& run);
void add_eval(CLI::App& app, Action& run);
void add_compare(CLI::App& app, Action& run);
void add_export(CLI::App& app, Action& run);
void add_import(CLI::App& app, Action& run);
void add_plot(CLI::App& app, Action& run);
void add_bench(CLI::App& app, Action& run);
void add_sweep(CLI::App& app, Action& run);

// `lwrl sweep --seeds`: "0-9" or "0,3,7" (InputError on anything else).
std::vector<uint64_t> parse_seeds(const std::string& text);

// The source tree (for tools/plot.py and tools/bench.sh): $LWRL_SOURCE_DIR or the build's.
std::string source_dir();
// The python that has torch and matplotlib: $LWRL_PYTHON or /usr/bin/python3.
std::string python();

}  // namespace lwrl::cli
