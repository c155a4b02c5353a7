// autocolor: the robot's color-vision service and its tools, one executable with subcommands.
#include <CLI/CLI.hpp>

#include <iostream>

#include "server/cli/serve_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"autocolor: autonomous color learning and illumination adaptation for a robot's camera"};
  app.require_subcommand(1);
  autocolor::cli::add_serve_command(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
