#include "core/color/color_model.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/color_samples.hpp"

namespace autocolor::color {
namespace {

using testing::gaussian_pixels;
using testing::isotropic;

TEST(ChiSquare3Quantile, MatchesTables) {
  EXPECT_NEAR(chi_square_3_quantile(0.95), 7.814728, 1e-5);
  EXPECT_NEAR(chi_square_3_quantile(0.995), 12.838156, 1e-5);
  EXPECT_NEAR(chi_square_3_quantile(0.5), 2.365974, 1e-5);
}

TEST(LikelyThreshold, GaussianRegionHoldsItsMass) {
  GaussianModel model;
  model.mean = {128, 100, 150};
  model.covariance << 30, 5, 0, 5, 20, -4, 0, -4, 12;
  const double threshold = likely_log_density_threshold(model, 0.995);
  EXPECT_NEAR(threshold, log_peak_density(model) - 0.5 * 12.838156, 1e-5);
  // Monte Carlo on continuous draws: the share inside is 0.995 within 4 standard errors.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  const Eigen::Matrix3d l = model.covariance.llt().matrixL();
  const int n = 100000;
  int inside = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x = model.mean + l * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    inside += log_density(model, x) >= threshold;
  }
  EXPECT_NEAR(inside / double(n), 0.995, 4 * std::sqrt(0.995 * 0.005 / n));
}

TEST(LikelyThreshold, HistogramRegionIsTheDensestBinsReachingTheMass) {
  // Bin shares 50, 30, 15, 4, 1 (of 100): 99% needs the first four bins, so the level is the 4-count bin's.
  std::vector<cv::Vec3b> samples;
  const int counts[] = {50, 30, 15, 4, 1};
  for (int bin = 0; bin < 5; ++bin) samples.insert(samples.end(), counts[bin], cv::Vec3b(8 * bin, 0, 0));
  const HistogramModel model = fit_histogram(samples, 32);
  EXPECT_NEAR(likely_log_density_threshold(model, 0.99), std::log(4 / 100.0 / 512.0), 1e-12);
  EXPECT_NEAR(likely_log_density_threshold(model, 0.80), std::log(30 / 100.0 / 512.0), 1e-12);
  EXPECT_NEAR(likely_log_density_threshold(model, 0.995), std::log(1 / 100.0 / 512.0), 1e-12);
}

ModelChoice choose(const std::vector<cv::Vec3b>& samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return choose_color_model(samples, ModelChoiceOptions{}, rng);
}

TEST(BootstrapChoice, PicksTheGaussianForGaussianSamples) {
  struct Case {
    Eigen::Vector3d mean;
    Eigen::Matrix3d covariance;
    std::size_t count;
  };
  Eigen::Matrix3d correlated;
  correlated << 60, 30, -10, 30, 40, 0, -10, 0, 15;
  const Case cases[] = {{{100, 120, 140}, isotropic(2), 2000},
                        {{60, 110, 170}, isotropic(6), 3000},
                        {{180, 90, 150}, correlated, 5000},
                        {{128, 128, 128}, isotropic(20), 4000}};
  std::uint64_t seed = 100;
  for (const Case& c : cases) {
    for (int trial = 0; trial < 3; ++trial, ++seed) {
      std::mt19937_64 rng(seed);
      const ModelChoice choice = choose(gaussian_pixels(c.mean, c.covariance, c.count, rng), seed);
      EXPECT_TRUE(std::holds_alternative<GaussianModel>(choice.model))
          << "seed " << seed << ": histogram won " << choice.histogram_wins << "/" << choice.resamples;
      EXPECT_LT(choice.mean_log_likelihood_gain, 0) << "seed " << seed;
    }
  }
}

TEST(BootstrapChoice, PicksTheHistogramForMultiModalSamples) {
  for (std::uint64_t seed = 200; seed < 206; ++seed) {
    std::mt19937_64 rng(seed);
    // Three well separated clusters (e.g. a shaded and a lit face of an object, and a highlight).
    std::vector<cv::Vec3b> samples = gaussian_pixels({60, 100, 170}, isotropic(4), 1500, rng);
    for (const auto& extra : {gaussian_pixels({140, 110, 160}, isotropic(4), 1500, rng),
                              gaussian_pixels({220, 125, 135}, isotropic(3), 1000, rng)})
      samples.insert(samples.end(), extra.begin(), extra.end());
    const ModelChoice choice = choose(samples, seed);
    ASSERT_TRUE(std::holds_alternative<HistogramModel>(choice.model))
        << "seed " << seed << ": histogram won " << choice.histogram_wins << "/" << choice.resamples;
    EXPECT_EQ(choice.histogram_wins, choice.resamples);
    EXPECT_EQ(std::get<HistogramModel>(choice.model).sample_count, 4000);
  }
}

TEST(BootstrapChoice, SameSeedSameChoice) {
  std::mt19937_64 rng(5);
  const auto samples = gaussian_pixels({100, 100, 100}, isotropic(8), 1000, rng);
  const ModelChoice a = choose(samples, 42), b = choose(samples, 42);
  EXPECT_EQ(a.histogram_wins, b.histogram_wins);
  EXPECT_EQ(a.mean_log_likelihood_gain, b.mean_log_likelihood_gain);
}

}  // namespace
}  // namespace autocolor::color
