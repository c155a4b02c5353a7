#include "server/cli/experiment_command.hpp"

#include "server/cli/experiments/localize.hpp"

namespace autocolor::cli {

void add_experiment_command(CLI::App& app) {
  CLI::App* experiment =
      app.add_subcommand("experiment", "Run one of the paper's experiments on the simulated robot (--json for JSON)");
  experiment->require_subcommand(1);
  add_localize_experiment(*experiment);
}

}  // namespace autocolor::cli
