#pragma once
// Colors to draw labels in (segmentation previews, the dashboard): fixed per FieldColor name.

#include <span>
#include <string>
#include <string_view>

#include "core/color/ycbcr.hpp"

namespace autocolor::color {

// The display color (B, G, R) of a label name; names that are no FieldColor get grey, unknown is black.
cv::Vec3b display_bgr(std::string_view label_name);

// A BGR picture of a label image: label l drawn in display_bgr(label_names[l]), kUnknownLabel (and labels
// beyond the names) in black.
cv::Mat3b render_labels(const LabelImage& labels, std::span<const std::string> label_names);

}  // namespace autocolor::color
