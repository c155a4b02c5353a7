#pragma once
// Straightforward implementations the fast paths are checked against (tests) and measured beside (bench).

#include <cmath>
#include <vector>

#include "core/color/ycbcr.hpp"
#include "core/illumination/rg_histogram.hpp"

namespace autocolor::illumination::testing {

// Per pixel in double precision, with the conversions of core/color/ycbcr.hpp.
inline RgHistogram reference_rg_histogram(const color::YccImage& frame, double min_rgb_sum = kDefaultMinRgbSum) {
  RgHistogram histogram;
  for (int row = 0; row < frame.rows; ++row)
    for (int col = 0; col < frame.cols; ++col) {
      const cv::Vec3b& p = frame(row, col);
      const color::Rgb rgb = color::ycc_to_clipped_rgb({double(p[0]), double(p[1]), double(p[2])});
      if (rgb.r + rgb.g + rgb.b < min_rgb_sum) continue;
      const color::Chromaticity c = color::chromaticity(rgb);
      histogram.add(rg_bin_index(rg_axis_bin(c.r), rg_axis_bin(c.g)));
    }
  return histogram;
}

// Eq. 3 term by term over all bins of two dense pdfs, 0·ln 0 = 0.
inline double dense_js_distance(const std::vector<double>& a, const std::vector<double>& b) {
  double kl_a = 0, kl_b = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double m = 0.5 * (a[i] + b[i]);
    if (a[i] > 0) kl_a += a[i] * std::log(a[i] / m);
    if (b[i] > 0) kl_b += b[i] * std::log(b[i] / m);
  }
  return 0.5 * (kl_a + kl_b);
}

}  // namespace autocolor::illumination::testing
