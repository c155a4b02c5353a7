#include "core/color/gaussian_model.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "tests/support/color_samples.hpp"

namespace autocolor::color {
namespace {

GaussianModel example_model() {
  GaussianModel model;
  model.mean = {120, 90, 160};
  model.covariance << 25, 6, -3,  //
      6, 16, 2,                   //
      -3, 2, 9;
  model.sample_count = 100;
  return model;
}

TEST(GaussianModel, LogDensityAtMeanIsTheNormaliser) {
  const GaussianModel model = example_model();
  const double expected = -0.5 * std::log(std::pow(2 * std::numbers::pi, 3) * model.covariance.determinant());
  EXPECT_NEAR(log_density(model, model.mean), expected, 1e-12);
  EXPECT_NEAR(log_peak_density(model), expected, 1e-12);
}

TEST(GaussianModel, LogDensityOffTheMeanFallsByHalfTheMahalanobisSquare) {
  const GaussianModel model = example_model();
  const Eigen::Vector3d pixel(131, 84, 150);
  const Eigen::Vector3d d = pixel - model.mean;
  const double mahalanobis_sq = d.dot(model.covariance.inverse() * d);
  EXPECT_NEAR(log_density(model, pixel), log_peak_density(model) - 0.5 * mahalanobis_sq, 1e-12);
}

TEST(GaussianModel, FitIsTheSampleMomentsPlusQuantisationVariance) {
  const std::vector<cv::Vec3b> samples = {{10, 20, 30}, {12, 20, 34}, {14, 26, 30}, {16, 22, 38}};
  const GaussianModel model = fit_gaussian(samples);
  EXPECT_DOUBLE_EQ(model.sample_count, 4);
  EXPECT_NEAR(model.mean[0], 13, 1e-12);
  EXPECT_NEAR(model.mean[1], 22, 1e-12);
  EXPECT_NEAR(model.mean[2], 33, 1e-12);
  // y: deviations -3 -1 1 3 -> variance 5; cb: -2 -2 4 0 -> 6; cr: -3 1 -3 5 -> 11; y-cb: (6+2+4+0)/4 = 3.
  EXPECT_NEAR(model.covariance(0, 0), 5 + kQuantisationVariance, 1e-12);
  EXPECT_NEAR(model.covariance(1, 1), 6 + kQuantisationVariance, 1e-12);
  EXPECT_NEAR(model.covariance(2, 2), 11 + kQuantisationVariance, 1e-12);
  EXPECT_NEAR(model.covariance(0, 1), 3, 1e-12);
  EXPECT_NEAR(model.covariance(1, 0), 3, 1e-12);
}

TEST(GaussianModel, FlatPatchStaysInvertible) {
  const std::vector<cv::Vec3b> samples(50, cv::Vec3b(255, 128, 128));
  const GaussianModel model = fit_gaussian(samples);
  EXPECT_TRUE(is_valid(model));
  EXPECT_TRUE(std::isfinite(log_density(model, {255, 128, 128})));
}

TEST(GaussianModel, FitRecoversTheGeneratingDistribution) {
  std::mt19937_64 rng(7);
  const GaussianModel truth = example_model();
  const GaussianModel model = fit_gaussian(testing::gaussian_pixels(truth.mean, truth.covariance, 40000, rng));
  // Standard errors: mean sigma/sqrt(n) <= 0.025; variance sigma^2 sqrt(2/n) <= 0.18 (+1/12 from rounding).
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(model.mean[i], truth.mean[i], 0.1);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(model.covariance(r, c), truth.covariance(r, c), 0.8) << r << c;
}

TEST(GaussianModel, ValidityRejectsNonPositiveDefiniteCovariance) {
  GaussianModel model = example_model();
  EXPECT_TRUE(is_valid(model));
  model.covariance(2, 2) = -1;
  EXPECT_FALSE(is_valid(model));
  model = example_model();
  model.covariance(0, 1) = 7;  // asymmetric
  EXPECT_FALSE(is_valid(model));
  model = example_model();
  model.mean[1] = std::nan("");
  EXPECT_FALSE(is_valid(model));
}

}  // namespace
}  // namespace autocolor::color
