#pragma once
// `autocolor models list|export|import`: the illuminations of a store, and moving them between robots.

#include <CLI/CLI.hpp>

namespace autocolor::cli {

void add_models_command(CLI::App& app);

}  // namespace autocolor::cli
