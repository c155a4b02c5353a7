#pragma once
// Which field colors a color map knows, and under which of its labels (matched by name).

#include <array>
#include <optional>

#include "core/color/color_map.hpp"
#include "core/color/label.hpp"

namespace autocolor::learning::internal {

using KnownColorLabels = std::array<std::optional<color::Label>, color::kFieldColorCount>;

// Only labels with a model count as known; nullptr knows nothing.
KnownColorLabels known_color_labels(const color::ColorMap* map);

}  // namespace autocolor::learning::internal
