#pragma once
// `autocolor experiment table2`: slow light change at standstill, without and with Adapt_minor (Table II).
#include <CLI/CLI.hpp>

namespace autocolor::cli {

void add_table2_experiment(CLI::App& experiment);

}  // namespace autocolor::cli
