#pragma once
// Camera-like frames for label scenes without the simulator: each label painted in a fixed YCbCr color with
// noise, unknown pixels in grey clutter, and a color map that labels each cell by the nearest of those colors.

#include <array>
#include <random>
#include <string>
#include <vector>

#include "core/color/color_map.hpp"
#include "core/color/label.hpp"
#include "core/color/ycbcr.hpp"

namespace autocolor::test {

inline const std::array<color::Ycc, color::kFieldColorCount>& field_color_ycc() {
  static const std::array<color::Ycc, color::kFieldColorCount> colors = {
      color::rgb_to_ycc({40, 140, 60}),   color::rgb_to_ycc({235, 235, 235}), color::rgb_to_ycc({250, 120, 20}),
      color::rgb_to_ycc({240, 100, 170}), color::rgb_to_ycc({230, 210, 40}),  color::rgb_to_ycc({30, 80, 200}),
      color::rgb_to_ycc({200, 30, 30}),   color::rgb_to_ycc({20, 20, 90})};
  return colors;
}

// Each label's color plus Gaussian noise of `noise_sd` levels per channel; unknown pixels become mid grey.
inline color::YccImage paint_labels(const color::LabelImage& labels, double noise_sd, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0, noise_sd);
  color::YccImage frame(labels.size());
  for (int v = 0; v < labels.rows; ++v)
    for (int u = 0; u < labels.cols; ++u) {
      const color::Label label = labels(v, u);
      const color::Ycc base = label < color::kFieldColorCount ? field_color_ycc()[label] : color::Ycc{128, 128, 128};
      frame(v, u) = {color::clamp_to_byte(base.y + noise(rng)), color::clamp_to_byte(base.cb + noise(rng)),
                     color::clamp_to_byte(base.cr + noise(rng))};
    }
  return frame;
}

// A map labelling each cell by the nearest field color within `radius` levels, else unknown.
inline color::ColorMap nearest_color_map(int bits_per_channel = 7, double radius = 40) {
  const int cells = 1 << bits_per_channel;
  std::vector<color::Label> table(static_cast<std::size_t>(cells) * cells * cells, color::kUnknownLabel);
  std::size_t index = 0;
  for (int y = 0; y < cells; ++y)
    for (int cb = 0; cb < cells; ++cb)
      for (int cr = 0; cr < cells; ++cr, ++index) {
        const double level_y = color::cell_center_level(y, bits_per_channel),
                     level_cb = color::cell_center_level(cb, bits_per_channel),
                     level_cr = color::cell_center_level(cr, bits_per_channel);
        double best = radius * radius;
        for (std::size_t l = 0; l < color::kFieldColorCount; ++l) {
          const color::Ycc& c = field_color_ycc()[l];
          const double d = (c.y - level_y) * (c.y - level_y) + (c.cb - level_cb) * (c.cb - level_cb) +
                           (c.cr - level_cr) * (c.cr - level_cr);
          if (d < best) {
            best = d;
            table[index] = static_cast<color::Label>(l);
          }
        }
      }
  return color::ColorMap(bits_per_channel, 0.995,
                         std::vector<std::string>(color::kFieldColorNames.begin(), color::kFieldColorNames.end()), {},
                         std::move(table));
}

}  // namespace autocolor::test
