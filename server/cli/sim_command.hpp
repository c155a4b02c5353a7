#pragma once
// `autocolor sim ...`: render simulated frames, write labelled data sets, measure a camera's noise and vignetting.

#include <CLI/CLI.hpp>

namespace autocolor::cli {

void add_sim_command(CLI::App& app);

}  // namespace autocolor::cli
