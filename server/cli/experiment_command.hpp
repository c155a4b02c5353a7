#pragma once
// `autocolor experiment ...`: the paper's experiments on the simulated robot, one subcommand each.
#include <CLI/CLI.hpp>

namespace autocolor::cli {

void add_experiment_command(CLI::App& app);

}  // namespace autocolor::cli
