#pragma once
// `autocolor serve`: the robot daemon (docs/daemon.md) — the loop on a robot, REST API and dashboard, live stream.

#include <CLI/CLI.hpp>

namespace autocolor::cli {

void add_serve_command(CLI::App& app);

}  // namespace autocolor::cli
