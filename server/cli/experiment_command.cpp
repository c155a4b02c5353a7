#include "server/cli/experiment_command.hpp"

#include "server/cli/experiments/localize.hpp"
#include "server/cli/experiments/table1.hpp"
#include "server/cli/experiments/table2.hpp"
#include "server/cli/experiments/table3.hpp"
#include "server/cli/experiments/unknown.hpp"

namespace autocolor::cli {

void add_experiment_command(CLI::App& app) {
  CLI::App* experiment =
      app.add_subcommand("experiment", "Run one of the paper's experiments on the simulated robot (--json for JSON)");
  experiment->require_subcommand(1);
  add_localize_experiment(*experiment);
  add_table1_experiment(*experiment);
  add_table2_experiment(*experiment);
  add_table3_experiment(*experiment);
  add_unknown_experiment(*experiment);
}

}  // namespace autocolor::cli
