#include "core/color/display_palette.hpp"

#include <array>

#include "core/color/label.hpp"

namespace autocolor::color {

cv::Vec3b display_bgr(std::string_view label_name) {
  // B, G, R in FieldColor order: green, white, orange, pink, yellow, blue, red, darkblue.
  static constexpr std::array<std::array<std::uint8_t, 3>, kFieldColorCount> kPalette = {{
      {0, 160, 0}, {255, 255, 255}, {0, 140, 255}, {203, 102, 255},
      {0, 230, 255}, {255, 160, 0}, {0, 0, 220}, {128, 0, 0},
  }};
  const std::optional<FieldColor> color = field_color_from_name(label_name);
  if (!color) return {128, 128, 128};
  const auto& c = kPalette[label_of(*color)];
  return {c[0], c[1], c[2]};
}

cv::Mat3b render_labels(const LabelImage& labels, std::span<const std::string> label_names) {
  std::array<cv::Vec3b, 256> lookup{};  // black by default
  for (std::size_t l = 0; l < label_names.size() && l < kUnknownLabel; ++l) lookup[l] = display_bgr(label_names[l]);
  cv::Mat3b picture(labels.size());
  for (int row = 0; row < labels.rows; ++row) {
    const Label* in = labels.ptr<Label>(row);
    cv::Vec3b* out = picture.ptr<cv::Vec3b>(row);
    for (int col = 0; col < labels.cols; ++col) out[col] = lookup[in[col]];
  }
  return picture;
}

}  // namespace autocolor::color
