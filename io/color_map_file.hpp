#pragma once
// Color map files (docs/colormap-format.md) on disk.

#include <filesystem>

#include "core/color/color_map.hpp"

namespace autocolor::io {

// Throws InputError naming the file: missing, unreadable, or not a valid color map (with the reason).
color::ColorMap read_color_map_file(const std::filesystem::path& path);

// Written atomically: a failed write leaves any previous file as it was.
void write_color_map_file(const std::filesystem::path& path, const color::ColorMap& map);

}  // namespace autocolor::io
