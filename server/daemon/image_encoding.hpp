#pragma once
// Images as the dashboard and Foxglove tools take them: JPEG of a camera frame, PNG of a label image
// in display colors, and base64 for JSON.

#include <span>
#include <string>
#include <vector>

#include "core/color/ycbcr.hpp"

namespace autocolor::daemon {

std::string encode_jpeg(const color::YccImage& frame, int quality = 85);
// Each pixel's label drawn in its display color (core/color/display_palette.hpp); unknown is black.
std::string encode_label_png(const color::LabelImage& labels, std::span<const std::string> label_names);
// An RGB image (3 channels in R, G, B order) as PNG.
std::string encode_rgb_png(const cv::Mat3b& rgb);
std::string base64(std::string_view bytes);

}  // namespace autocolor::daemon
