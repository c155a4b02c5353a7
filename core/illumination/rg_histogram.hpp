#pragma once
// The (r, g) chromaticity histogram of a frame (paper §V-A.1): 64 × 64 bins over normalised RGB.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/color/ycbcr.hpp"

namespace autocolor::illumination {

inline constexpr int kRgBinsPerAxis = 64;
inline constexpr int kRgBinCount = kRgBinsPerAxis * kRgBinsPerAxis;

// Bin of one chromaticity coordinate in [0, 1]; 1.0 falls into the last bin.
constexpr int rg_axis_bin(double chromaticity) {
  const int bin = static_cast<int>(chromaticity * kRgBinsPerAxis);
  return bin < 0 ? 0 : bin >= kRgBinsPerAxis ? kRgBinsPerAxis - 1 : bin;
}
constexpr int rg_bin_index(int r_bin, int g_bin) { return r_bin * kRgBinsPerAxis + g_bin; }

// Pixels whose clipped R+G+B is below this carry no usable chromaticity: one 8-bit step in a channel
// moves r or g by up to 1/(R+G+B), more than a bin (1/64) below 64. See docs/illumination.md.
inline constexpr double kDefaultMinRgbSum = 64.0;

// A normalised (r, g) histogram kept sparse: its non-zero bins in increasing order, their probability
// mass (summing to 1) and mass·ln(mass), precomputed for the JS distance. Empty when no pixel counted.
class RgPdf {
 public:
  RgPdf() = default;
  // weights: kRgBinCount finite non-negative values of any scale (counts, masses); normalised here.
  // Throws std::invalid_argument otherwise.
  static RgPdf from_weights(std::span<const double> weights);
  static RgPdf from_counts(std::span<const std::uint32_t> counts);

  bool empty() const { return bins_.empty(); }
  std::span<const std::uint16_t> bins() const { return bins_; }
  std::span<const double> mass() const { return mass_; }
  std::span<const double> mass_log_mass() const { return mass_log_mass_; }
  // The dense pdf (kRgBinCount values), for display and oracles.
  std::vector<double> dense() const;

 private:
  template <typename Weight>
  static RgPdf from_dense(std::span<const Weight> weights);

  std::vector<std::uint16_t> bins_;
  std::vector<double> mass_;
  std::vector<double> mass_log_mass_;
};

// Counts of pixels per (r, g) bin, index rg_bin_index(r_bin, g_bin).
class RgHistogram {
 public:
  void add(int bin, std::uint32_t count = 1);
  std::uint32_t count(int r_bin, int g_bin) const { return counts_[rg_bin_index(r_bin, g_bin)]; }
  const std::array<std::uint32_t, kRgBinCount>& counts() const { return counts_; }
  // Pixels counted (those bright enough); the sum of all bins.
  std::uint64_t pixel_count() const { return pixel_count_; }
  RgPdf pdf() const { return RgPdf::from_counts(counts_); }

 private:
  std::array<std::uint32_t, kRgBinCount> counts_{};
  std::uint64_t pixel_count_ = 0;
};

// The histogram of a YCbCr frame: each pixel to full-range BT.601 RGB clipped to [0, 255] (as a camera's
// RGB output), r = R/(R+G+B), g = G/(R+G+B); pixels with R+G+B < min_rgb_sum are left out
// (min_rgb_sum must be positive: std::invalid_argument otherwise).
// Computed in single precision: a bin can differ from exact arithmetic only for a pixel whose r·64 or
// g·64 lies within ~1e-5 of a bin edge.
RgHistogram rg_histogram(const color::YccImage& frame, double min_rgb_sum = kDefaultMinRgbSum);

}  // namespace autocolor::illumination
