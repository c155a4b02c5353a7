#pragma once
// Seeded synthetic inputs: (r, g) histograms from a known generating process, and field-like frames.

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/color/ycbcr.hpp"
#include "core/illumination/rg_histogram.hpp"

namespace autocolor::illumination::testing {

// One illumination as a generating process: frames see a mixture of colored surfaces, each a Gaussian
// blob in (r, g) bin coordinates; how much of each a frame sees varies from frame to frame (viewpoint).
struct SyntheticIllumination {
  struct Blob {
    double r_bin, g_bin, sd_bins, weight;
  };
  std::vector<Blob> blobs;
  double weight_jitter = 0.4;  // sd of the log of each blob's share in one frame

  // The same surfaces under light shifted by (dr, dg) bins.
  SyntheticIllumination shifted(double dr, double dg) const {
    SyntheticIllumination out = *this;
    for (Blob& blob : out.blobs) {
      blob.r_bin += dr;
      blob.g_bin += dg;
    }
    return out;
  }

  RgHistogram sample(std::mt19937_64& rng, int pixels) const {
    std::normal_distribution<double> normal(0.0, 1.0);
    std::vector<double> shares;
    for (const Blob& blob : blobs) shares.push_back(blob.weight * std::exp(weight_jitter * normal(rng)));
    std::discrete_distribution<std::size_t> pick(shares.begin(), shares.end());
    RgHistogram histogram;
    auto to_bin = [](double v) { return std::clamp(static_cast<int>(std::floor(v)), 0, kRgBinsPerAxis - 1); };
    for (int i = 0; i < pixels; ++i) {
      const Blob& blob = blobs[pick(rng)];
      histogram.add(rg_bin_index(to_bin(blob.r_bin + blob.sd_bins * normal(rng)),
                                 to_bin(blob.g_bin + blob.sd_bins * normal(rng))));
    }
    return histogram;
  }
};

// Field surfaces (carpet, lines, beacons, goals, ball) in (r, g) bins under a warm light.
inline SyntheticIllumination field_illumination() {
  return {{{22, 30, 1.5, 0.55},   // green carpet
           {23, 21, 1.0, 0.15},   // white lines and walls
           {31, 19, 1.5, 0.08},   // pink
           {30, 28, 1.5, 0.07},   // yellow
           {15, 22, 1.5, 0.07},   // blue
           {38, 20, 1.5, 0.04},   // orange ball
           {21, 21, 3.0, 0.04}}}; // clutter beyond the field
}

// A 208 × 160 field-like frame: colored regions with sensor noise, some dark and some clipped pixels.
inline color::YccImage field_frame(std::mt19937_64& rng, double noise_sd = 4.0) {
  struct Region {
    color::Rgb color;
    int rows;
  };
  const Region regions[] = {{{25, 25, 30}, 12},    {{120, 125, 130}, 20}, {{230, 110, 160}, 14},
                            {{220, 210, 60}, 14},  {{40, 90, 190}, 14},   {{245, 245, 240}, 10},
                            {{50, 140, 60}, 70},   {{250, 120, 40}, 6}};
  std::normal_distribution<double> noise(0.0, noise_sd);
  color::YccImage frame(160, 208);
  int row = 0;
  for (const Region& region : regions)
    for (int r = 0; r < region.rows && row < frame.rows; ++r, ++row)
      for (int col = 0; col < frame.cols; ++col) {
        const double shade = 0.8 + 0.4 * col / frame.cols;  // vignetting-like gradient
        const color::Ycc p = color::rgb_to_ycc({region.color.r * shade, region.color.g * shade, region.color.b * shade});
        frame(row, col) = {color::clamp_to_byte(p.y + noise(rng)), color::clamp_to_byte(p.cb + noise(rng)),
                           color::clamp_to_byte(p.cr + noise(rng))};
      }
  return frame;
}

}  // namespace autocolor::illumination::testing
