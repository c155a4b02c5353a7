#pragma once
// `autocolor experiment table3`: find-and-walk-to-object under light changes with each adaptation (Table III).
#include <CLI/CLI.hpp>

namespace autocolor::cli {

void add_table3_experiment(CLI::App& experiment);

}  // namespace autocolor::cli
