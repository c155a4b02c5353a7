#pragma once
// A plane of the color map's table as a picture for the dashboard: one channel held at a cell index, each
// cell of the other two drawn in its label's display color.

#include <optional>
#include <string>
#include <string_view>

#include "core/color/color_map.hpp"

namespace autocolor::daemon {

enum class SliceAxis { Y, Cb, Cr };
std::optional<SliceAxis> parse_slice_axis(std::string_view text);  // "y", "cb", "cr"

// The plane as a label image (2^bits × 2^bits). Columns run along the first remaining channel (Cb for a Y
// slice, Y otherwise), rows along the second (Cr, or Cb for a Cr slice), from 0 at the top.
color::LabelImage colormap_slice(const color::ColorMap& map, SliceAxis axis, int index);
std::string colormap_slice_png(const color::ColorMap& map, SliceAxis axis, int index);

}  // namespace autocolor::daemon
