#pragma once
// `autocolor plan ...`: the planner of Algorithm 2 — run its training phase on the simulated robot and store the
// learned models (train), or print the motion sequence chosen from a start pose (show).

#include <CLI/CLI.hpp>

namespace autocolor::cli {

void add_plan_command(CLI::App& app);

}  // namespace autocolor::cli
