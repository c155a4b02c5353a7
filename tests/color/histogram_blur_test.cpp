#include "core/color/histogram_blur.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tests/support/color_samples.hpp"

namespace autocolor::color {
namespace {

TEST(HistogramBlur, KeepsEveryBinsTotal) {
  std::mt19937_64 rng(5);
  const HistogramModel model =
      fit_histogram(testing::gaussian_pixels({120, 90, 160}, testing::isotropic(6), 800, rng), 32);
  const HistogramModel blurred = blur_histogram(model, [](const Eigen::Vector3d& levels) {
    return testing::isotropic(4 + 0.05 * levels.x());  // a kernel that changes over the grid
  });
  EXPECT_TRUE(is_valid(blurred));
  double total = 0;
  for (double count : blurred.counts) total += count;
  EXPECT_NEAR(total, model.sample_count, 1e-9 * model.sample_count);
  EXPECT_DOUBLE_EQ(blurred.sample_count, model.sample_count);
}

// One occupied bin far from the grid's edges: the shares are the normalised Gaussian weights of the bin offsets,
// with the kernel widened by the bin's own quantisation variance, counted here by brute force over the grid.
TEST(HistogramBlur, OneBinSpreadsAsTheDiscreteGaussianOfItsKernel) {
  const std::vector<cv::Vec3b> samples(10, cv::Vec3b(128, 128, 128));
  const HistogramModel model = fit_histogram(samples, 32);
  const double sd_levels = 12, width = 8;
  const HistogramModel blurred = blur_histogram(model, [&](const Eigen::Vector3d&) { return testing::isotropic(sd_levels); });
  const double variance_bins = sd_levels * sd_levels / (width * width) + 1.0 / 12.0;
  const int reach = static_cast<int>(std::ceil(3 * std::sqrt(variance_bins)));
  double norm = 0;
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dcb = -reach; dcb <= reach; ++dcb)
      for (int dcr = -reach; dcr <= reach; ++dcr) norm += std::exp(-0.5 * (dy * dy + dcb * dcb + dcr * dcr) / variance_bins);
  const auto share = [&](int dy, int dcb, int dcr) {
    return blurred.counts[((16u + dy) * 32 + (16 + dcb)) * 32 + (16 + dcr)] / model.sample_count;
  };
  EXPECT_NEAR(share(0, 0, 0), 1 / norm, 1e-12);
  EXPECT_NEAR(share(1, 0, 0), std::exp(-0.5 / variance_bins) / norm, 1e-12);
  EXPECT_NEAR(share(-2, 1, 1), std::exp(-0.5 * 6 / variance_bins) / norm, 1e-12);
  EXPECT_EQ(share(reach + 1, 0, 0), 0);
}

// A kernel stretched along Y spreads a bin along Y much farther than across chroma.
TEST(HistogramBlur, AnElongatedKernelSpreadsAlongItsLongAxis) {
  const std::vector<cv::Vec3b> samples(10, cv::Vec3b(128, 128, 128));
  const HistogramModel model = fit_histogram(samples, 32);
  Eigen::Matrix3d along_y = Eigen::Matrix3d::Zero();
  along_y(0, 0) = 32 * 32;
  const HistogramModel blurred = blur_histogram(model, [&](const Eigen::Vector3d&) { return along_y; });
  const auto count = [&](int dy, int dcb) { return blurred.counts[((16u + dy) * 32 + (16 + dcb)) * 32 + 16]; };
  EXPECT_GT(count(4, 0), 0.1 * count(0, 0));  // 4 bins = 1 sd along Y
  EXPECT_LT(count(0, 1), 1e-2 * count(0, 0));  // 1 bin across, with only the quantisation's 1/12 bin² of spread
}

}  // namespace
}  // namespace autocolor::color
