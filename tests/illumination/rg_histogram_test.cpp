#include "core/illumination/rg_histogram.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "tests/illumination/oracles.hpp"
#include "tests/illumination/synthetic.hpp"

namespace autocolor::illumination {
namespace {

cv::Vec3b ycc_pixel_of_rgb(double r, double g, double b) {
  const color::Ycc p = color::rgb_to_ycc({r, g, b});
  return {color::clamp_to_byte(p.y), color::clamp_to_byte(p.cb), color::clamp_to_byte(p.cr)};
}

TEST(RgHistogram, PixelsOfKnownChromaticityLandInTheirBins) {
  // Each pixel's RGB has chromaticity at the centre of bin (r_bin, g_bin) and R+G+B = 450. Rounding Y, Cb,
  // Cr to bytes moves each channel by at most ~1.2 levels, so r and g by at most ~0.005 < half a bin (0.0078).
  constexpr double kSum = 450;
  std::vector<std::pair<int, int>> expected;
  for (int r_bin = 0; r_bin < kRgBinsPerAxis; r_bin += 2)
    for (int g_bin = 0; g_bin < kRgBinsPerAxis; g_bin += 2) {
      const double r = (r_bin + 0.5) / kRgBinsPerAxis, g = (g_bin + 0.5) / kRgBinsPerAxis, b = 1 - r - g;
      if (b < 0.02 || r * kSum > 254 || g * kSum > 254 || b * kSum > 254) continue;  // not a displayable RGB
      expected.emplace_back(r_bin, g_bin);
    }
  ASSERT_GT(expected.size(), 100u);
  color::YccImage frame(1, static_cast<int>(expected.size()));
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const double r = (expected[i].first + 0.5) / kRgBinsPerAxis, g = (expected[i].second + 0.5) / kRgBinsPerAxis;
    frame(0, static_cast<int>(i)) = ycc_pixel_of_rgb(r * kSum, g * kSum, (1 - r - g) * kSum);
  }
  const RgHistogram histogram = rg_histogram(frame);
  EXPECT_EQ(histogram.pixel_count(), expected.size());
  for (const auto& [r_bin, g_bin] : expected) EXPECT_EQ(histogram.count(r_bin, g_bin), 1u) << r_bin << "," << g_bin;
}

TEST(RgHistogram, GreyIsOneThirdEach) {
  color::YccImage frame(3, 4, cv::Vec3b(100, 128, 128));  // R = G = B = 100
  const RgHistogram histogram = rg_histogram(frame);
  EXPECT_EQ(histogram.count(21, 21), 12u);  // 64/3 = 21.33
  EXPECT_EQ(histogram.pixel_count(), 12u);
}

TEST(RgHistogram, ClipsLikeACameraBeforeNormalising) {
  // Y = 200, Cr = 255: R = 200 + 1.402·127 = 378.05 → clipped to 255; G = 200 − 0.714136·127 = 109.305;
  // B = 200. Clipped r = 255/564.305 = 0.45188 → bin 28, g = 0.19370 → bin 12 (unclipped r would be bin 35).
  color::YccImage frame(1, 1, cv::Vec3b(200, 128, 255));
  const RgHistogram histogram = rg_histogram(frame);
  EXPECT_EQ(histogram.count(28, 12), 1u);
}

TEST(RgHistogram, DarkPixelsAreLeftOut) {
  // Grey pixels have R+G+B = 3Y: Y = 21 gives 63 (< 64, dropped), Y = 22 gives 66 (kept).
  color::YccImage frame(2, 5, cv::Vec3b(21, 128, 128));
  frame(0, 0) = frame(1, 4) = cv::Vec3b(22, 128, 128);
  frame(1, 1) = cv::Vec3b(0, 128, 128);  // black: no chromaticity at all
  const RgHistogram histogram = rg_histogram(frame);
  EXPECT_EQ(histogram.pixel_count(), 2u);
  EXPECT_EQ(histogram.count(21, 21), 2u);
  // A higher threshold drops the Y = 22 pixels too; zero keeps everything but black.
  EXPECT_EQ(rg_histogram(frame, 70.0).pixel_count(), 0u);
  EXPECT_EQ(rg_histogram(frame, 1e-9).pixel_count(), 9u);
}

TEST(RgHistogram, MatchesDoublePrecisionOracleExceptAtBinEdges) {
  // Random bytes cover every clipping case; single precision may only disagree where the exact r·64 or
  // g·64 is within 1e-4 of an integer, and then by one bin.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  color::YccImage frame(160, 208);
  for (auto& p : frame) p = cv::Vec3b(uchar(byte(rng)), uchar(byte(rng)), uchar(byte(rng)));
  const RgHistogram fast = rg_histogram(frame);
  const RgHistogram oracle = testing::reference_rg_histogram(frame);
  EXPECT_EQ(fast.pixel_count(), oracle.pixel_count());
  int mismatches = 0, near_edge = 0;
  for (const auto& p : frame) {
    color::YccImage one(1, 1, p);
    const auto f = rg_histogram(one), o = testing::reference_rg_histogram(one);
    if (f.counts() == o.counts()) continue;
    ++mismatches;
    const color::Rgb rgb = color::ycc_to_clipped_rgb({double(p[0]), double(p[1]), double(p[2])});
    const color::Chromaticity c = color::chromaticity(rgb);
    const double r_edge = std::abs(c.r * 64 - std::round(c.r * 64)), g_edge = std::abs(c.g * 64 - std::round(c.g * 64));
    near_edge += std::min(r_edge, g_edge) < 1e-4;
  }
  EXPECT_EQ(mismatches, near_edge);
  EXPECT_LT(mismatches, 10);  // of 33,280 pixels
}

TEST(RgHistogram, FieldFrameMatchesOracle) {
  std::mt19937_64 rng(11);
  const color::YccImage frame = testing::field_frame(rng);
  const RgHistogram fast = rg_histogram(frame), oracle = testing::reference_rg_histogram(frame);
  std::uint64_t differing = 0;
  for (int bin = 0; bin < kRgBinCount; ++bin)
    differing += std::abs(std::int64_t(fast.counts()[bin]) - std::int64_t(oracle.counts()[bin]));
  EXPECT_EQ(fast.pixel_count(), oracle.pixel_count());
  EXPECT_LE(differing, 4u);
  EXPECT_LT(fast.pixel_count(), frame.total());  // the dark band is left out
}

TEST(RgPdf, NormalisesAndKeepsOnlyNonZeroBinsInOrder) {
  RgHistogram histogram;
  histogram.add(rg_bin_index(40, 2), 3);
  histogram.add(rg_bin_index(1, 63), 1);
  const RgPdf pdf = histogram.pdf();
  ASSERT_EQ(pdf.bins().size(), 2u);
  EXPECT_EQ(pdf.bins()[0], rg_bin_index(1, 63));
  EXPECT_EQ(pdf.bins()[1], rg_bin_index(40, 2));
  EXPECT_DOUBLE_EQ(pdf.mass()[0], 0.25);
  EXPECT_DOUBLE_EQ(pdf.mass()[1], 0.75);
  EXPECT_DOUBLE_EQ(pdf.mass_log_mass()[1], 0.75 * std::log(0.75));
  const std::vector<double> dense = pdf.dense();
  EXPECT_DOUBLE_EQ(std::accumulate(dense.begin(), dense.end(), 0.0), 1.0);
  EXPECT_TRUE(RgHistogram().pdf().empty());
}

TEST(RgPdf, RejectsWrongSizesAndNegativeOrNonFiniteWeights) {
  EXPECT_THROW(RgPdf::from_weights(std::vector<double>(100, 1.0)), std::invalid_argument);
  std::vector<double> weights(kRgBinCount, 1.0);
  weights[7] = -1;
  EXPECT_THROW(RgPdf::from_weights(weights), std::invalid_argument);
  weights[7] = std::nan("");
  EXPECT_THROW(RgPdf::from_weights(weights), std::invalid_argument);
  EXPECT_THROW(rg_histogram(color::YccImage(2, 2), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace autocolor::illumination
