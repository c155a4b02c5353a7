#include "core/illumination/rg_histogram.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace autocolor::illumination {

template <typename Weight>
RgPdf RgPdf::from_dense(std::span<const Weight> weights) {
  if (weights.size() != static_cast<std::size_t>(kRgBinCount))
    throw std::invalid_argument("RgPdf: expected " + std::to_string(kRgBinCount) + " bins, got " +
                                std::to_string(weights.size()));
  double total = 0;
  std::size_t non_zero = 0;
  for (const Weight w : weights) {
    if (!(w >= 0) || !std::isfinite(static_cast<double>(w)))
      throw std::invalid_argument("RgPdf: bin weights must be finite and non-negative");
    total += static_cast<double>(w);
    non_zero += w > 0;
  }
  RgPdf pdf;
  if (total <= 0) return pdf;
  pdf.bins_.reserve(non_zero);
  pdf.mass_.reserve(non_zero);
  pdf.mass_log_mass_.reserve(non_zero);
  for (int bin = 0; bin < kRgBinCount; ++bin) {
    if (weights[bin] <= 0) continue;
    const double p = static_cast<double>(weights[bin]) / total;
    pdf.bins_.push_back(static_cast<std::uint16_t>(bin));
    pdf.mass_.push_back(p);
    pdf.mass_log_mass_.push_back(p * std::log(p));
  }
  return pdf;
}

RgPdf RgPdf::from_weights(std::span<const double> weights) { return from_dense(weights); }
RgPdf RgPdf::from_counts(std::span<const std::uint32_t> counts) { return from_dense(counts); }

std::vector<double> RgPdf::dense() const {
  std::vector<double> out(kRgBinCount, 0.0);
  for (std::size_t i = 0; i < bins_.size(); ++i) out[bins_[i]] = mass_[i];
  return out;
}

void RgHistogram::add(int bin, std::uint32_t count) {
  assert(bin >= 0 && bin < kRgBinCount);
  counts_[bin] += count;
  pixel_count_ += count;
}

namespace {

// Index written for a pixel too dark to count; one past the last real bin.
constexpr std::uint16_t kDarkBin = kRgBinCount;
// Pixels converted per pass: the bin indices of a chunk sit in a small stack buffer, so the arithmetic
// loop has no stores to the histogram and vectorises.
constexpr int kChunk = 256;

float clip_channel(float v) { return std::min(255.0f, std::max(0.0f, v)); }

void bin_chunk(const cv::Vec3b* pixels, int n, float min_rgb_sum, std::uint16_t* out) {
  for (int i = 0; i < n; ++i) {
    const float y = pixels[i][0], cb = pixels[i][1] - 128.0f, cr = pixels[i][2] - 128.0f;
    const float r = clip_channel(y + 1.402f * cr);
    const float g = clip_channel(y - 0.344136f * cb - 0.714136f * cr);
    const float b = clip_channel(y + 1.772f * cb);
    const float sum = r + g + b;
    const float scale = kRgBinsPerAxis / std::max(sum, 1e-6f);  // black stays finite: 0 · scale = 0
    const int r_bin = std::min(kRgBinsPerAxis - 1, static_cast<int>(r * scale));
    const int g_bin = std::min(kRgBinsPerAxis - 1, static_cast<int>(g * scale));
    out[i] = sum >= min_rgb_sum ? static_cast<std::uint16_t>(r_bin * kRgBinsPerAxis + g_bin) : kDarkBin;
  }
}

}  // namespace

RgHistogram rg_histogram(const color::YccImage& frame, double min_rgb_sum) {
  if (!(min_rgb_sum > 0))
    throw std::invalid_argument("rg_histogram: min_rgb_sum must be positive (black has no chromaticity), got " +
                                std::to_string(min_rgb_sum));
  // Counting goes into two interleaved tables so runs of one colour (the usual frame) do not make each
  // increment wait for the previous store to the same bin.
  std::array<std::array<std::uint32_t, kRgBinCount + 1>, 2> tables{};
  std::array<std::uint16_t, kChunk> bins;
  const auto threshold = static_cast<float>(min_rgb_sum);
  for (int row = 0; row < frame.rows; ++row) {
    const cv::Vec3b* pixels = frame.ptr<cv::Vec3b>(row);
    for (int start = 0; start < frame.cols; start += kChunk) {
      const int n = std::min(kChunk, frame.cols - start);
      bin_chunk(pixels + start, n, threshold, bins.data());
      int i = 0;
      for (; i + 1 < n; i += 2) {
        ++tables[0][bins[i]];
        ++tables[1][bins[i + 1]];
      }
      if (i < n) ++tables[0][bins[i]];
    }
  }
  RgHistogram histogram;
  for (int bin = 0; bin < kRgBinCount; ++bin) {
    const std::uint32_t count = tables[0][bin] + tables[1][bin];
    if (count > 0) histogram.add(bin, count);
  }
  return histogram;
}

}  // namespace autocolor::illumination
