#include "core/color/histogram_model.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/color_samples.hpp"

namespace autocolor::color {
namespace {

TEST(HistogramModel, BinsSplitLevelsEvenly) {
  EXPECT_EQ(channel_bin(0, 32), 0);
  EXPECT_EQ(channel_bin(7, 32), 0);
  EXPECT_EQ(channel_bin(8, 32), 1);
  EXPECT_EQ(channel_bin(255, 32), 31);
  EXPECT_EQ(channel_bin(255.9, 32), 31);
  EXPECT_EQ(channel_bin(85, 3), 0);  // 85 * 3 / 256 = 0.996
  EXPECT_EQ(channel_bin(86, 3), 1);
  HistogramModel model;
  model.bins_per_channel = 32;
  EXPECT_EQ(model.bin_index({8, 16, 255}), (1u * 32 + 2) * 32 + 31);
}

TEST(HistogramModel, DensityIsShareOverVolume) {
  const std::vector<cv::Vec3b> samples = {{0, 0, 0}, {1, 2, 3}, {7, 7, 7}, {200, 100, 50}};
  const HistogramModel model = fit_histogram(samples, 32);
  EXPECT_DOUBLE_EQ(model.sample_count, 4);
  EXPECT_DOUBLE_EQ(bin_volume(model), 512);
  EXPECT_NEAR(log_density(model, {3, 3, 3}), std::log(3.0 / 4.0 / 512.0), 1e-12);
  EXPECT_NEAR(log_density(model, {201, 103, 55}), std::log(1.0 / 4.0 / 512.0), 1e-12);
  EXPECT_EQ(log_density(model, {100, 100, 100}), -std::numeric_limits<double>::infinity());
}

TEST(HistogramModel, DensityIntegratesToOne) {
  std::mt19937_64 rng(3);
  for (int bins : {8, 16, 32, 20}) {
    const HistogramModel model =
        fit_histogram(testing::gaussian_pixels({100, 120, 140}, testing::isotropic(30), 5000, rng), bins);
    const double width = 256.0 / bins;
    double integral = 0;
    for (int y = 0; y < bins; ++y)
      for (int cb = 0; cb < bins; ++cb)
        for (int cr = 0; cr < bins; ++cr) {
          const Eigen::Vector3d center((y + 0.5) * width, (cb + 0.5) * width, (cr + 0.5) * width);
          integral += std::exp(log_density(model, center)) * bin_volume(model);
        }
    EXPECT_NEAR(integral, 1.0, 1e-9) << bins << " bins";
  }
}

TEST(HistogramModel, BinLogDensitiesMatchPointwiseLogDensity) {
  std::mt19937_64 rng(4);
  const HistogramModel model =
      fit_histogram(testing::gaussian_pixels({60, 200, 90}, testing::isotropic(10), 3000, rng), 16);
  const std::vector<double> logs = bin_log_densities(model);
  for (int i = 0; i < 200; ++i) {
    const cv::Vec3b p(static_cast<unsigned char>(rng() % 256), static_cast<unsigned char>(rng() % 256),
                      static_cast<unsigned char>(rng() % 256));
    EXPECT_EQ(logs[model.bin_index(p)], log_density(model, Eigen::Vector3d(p[0], p[1], p[2])));
  }
}

TEST(HistogramModel, ValidityChecksCountsAgainstBinsAndTotal) {
  HistogramModel model = fit_histogram(std::vector<cv::Vec3b>{{1, 2, 3}, {4, 5, 6}}, 4);
  EXPECT_TRUE(is_valid(model));
  model.sample_count = 3;
  EXPECT_FALSE(is_valid(model));
  model.sample_count = 2;
  model.counts.pop_back();
  EXPECT_FALSE(is_valid(model));
}

}  // namespace
}  // namespace autocolor::color
