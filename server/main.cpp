// autocolor: the robot's color-vision service and its tools, one executable with subcommands.
#include <CLI/CLI.hpp>

#include <iostream>

#include "server/cli/colormap_command.hpp"
#include "server/cli/experiment_command.hpp"
#include "server/cli/models_command.hpp"
#include "server/cli/plan_command.hpp"
#include "server/cli/serve_command.hpp"
#include "server/cli/sim_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"autocolor: autonomous color learning and illumination adaptation for a robot's camera"};
  app.require_subcommand(1);
  autocolor::cli::add_sim_command(app);
  autocolor::cli::add_serve_command(app);
  autocolor::cli::add_colormap_command(app);
  autocolor::cli::add_plan_command(app);
  autocolor::cli::add_models_command(app);
  autocolor::cli::add_experiment_command(app);
  // Every command's errors end here: one line on stderr, exit code 2, never a stack trace.
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "autocolor: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
