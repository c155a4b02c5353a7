#pragma once
// Full-range BT.601 YCbCr (as the ERS-7 camera delivers it), RGB, and normalised (r, g) chromaticity.

#include <cstdint>

#include <opencv2/core/mat.hpp>

namespace autocolor::color {

// A camera frame: 3 channels per pixel holding Y, Cb, Cr in that order (not B, G, R).
using YccImage = cv::Mat3b;
// One label per pixel (see label.hpp).
using LabelImage = cv::Mat1b;

struct Rgb {
  double r = 0, g = 0, b = 0;  // 0..255, unclipped
};
struct Ycc {
  double y = 0, cb = 0, cr = 0;  // 0..255, Cb and Cr centred on 128
};

// JFIF / full-range BT.601: Y in [0, 255], Cb and Cr in [0, 255] with 128 as neutral.
constexpr Ycc rgb_to_ycc(const Rgb& p) {
  return {0.299 * p.r + 0.587 * p.g + 0.114 * p.b,
          128.0 - 0.168736 * p.r - 0.331264 * p.g + 0.5 * p.b,
          128.0 + 0.5 * p.r - 0.418688 * p.g - 0.081312 * p.b};
}

constexpr Rgb ycc_to_rgb(const Ycc& p) {
  const double cb = p.cb - 128.0, cr = p.cr - 128.0;
  return {p.y + 1.402 * cr, p.y - 0.344136 * cb - 0.714136 * cr, p.y + 1.772 * cb};
}

constexpr std::uint8_t clamp_to_byte(double v) {
  return v <= 0.0 ? 0 : v >= 255.0 ? 255 : static_cast<std::uint8_t>(v + 0.5);
}

// RGB of a YCbCr pixel clipped to the displayable range, as a camera's RGB output would be.
constexpr Rgb ycc_to_clipped_rgb(const Ycc& p) {
  const Rgb rgb = ycc_to_rgb(p);
  auto clip = [](double v) { return v < 0.0 ? 0.0 : v > 255.0 ? 255.0 : v; };
  return {clip(rgb.r), clip(rgb.g), clip(rgb.b)};
}

// Normalised chromaticity r = R/(R+G+B), g = G/(R+G+B); b = 1 - r - g is redundant.
struct Chromaticity {
  double r = 0, g = 0;
};
// Undefined for black (R+G+B = 0); callers drop pixels too dark to carry chromaticity first.
constexpr Chromaticity chromaticity(const Rgb& p) {
  const double sum = p.r + p.g + p.b;
  return {p.r / sum, p.g / sum};
}

// Converts a whole frame between YCbCr and OpenCV's BGR order (for previews and RGB-declared datasets).
cv::Mat3b ycc_image_to_bgr(const YccImage& ycc);
YccImage bgr_image_to_ycc(const cv::Mat3b& bgr);

}  // namespace autocolor::color
