#pragma once
// `autocolor colormap train|eval|segment`: color maps from hand-labelled image folders, scored against them,
// and applied to single images.

#include <CLI/CLI.hpp>

namespace autocolor::cli {

void add_colormap_command(CLI::App& app);

}  // namespace autocolor::cli
