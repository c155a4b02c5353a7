#pragma once
// `autocolor experiment unknown`: a light never met: detect it, learn it, recognise it again.
#include <CLI/CLI.hpp>

namespace autocolor::cli {

void add_unknown_experiment(CLI::App& experiment);

}  // namespace autocolor::cli
