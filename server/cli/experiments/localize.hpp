#pragma once
// `autocolor experiment localize`: localization accuracy with a given color map (Table I's rows).
#include <CLI/CLI.hpp>

namespace autocolor::cli {

void add_localize_experiment(CLI::App& experiment);

}  // namespace autocolor::cli
