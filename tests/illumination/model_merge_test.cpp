#include "core/illumination/model_merge.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace autocolor::illumination {
namespace {

color::GaussianModel gaussian(const Eigen::Vector3d& mean, const Eigen::Matrix3d& covariance, double samples) {
  return {mean, covariance, samples};
}

Eigen::Matrix3d random_covariance(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 10.0);
  Eigen::Matrix3d a;
  for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = normal(rng);
  return a * a.transpose() + Eigen::Matrix3d::Identity();
}

TEST(MergeGaussian, EqualsTheNormalisedProductOfTheTwoGaussians) {
  // N(μ1, Σ1) · N(μ2, Σ2) ∝ N(μ, Σ) with Σ = (Σ1^-1 + Σ2^-1)^-1, μ = Σ (Σ1^-1 μ1 + Σ2^-1 μ2).
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> level(0.0, 255.0);
  for (int trial = 0; trial < 200; ++trial) {
    const color::GaussianModel old_model =
        gaussian({level(rng), level(rng), level(rng)}, random_covariance(rng), 500);
    const color::GaussianModel new_model =
        gaussian({level(rng), level(rng), level(rng)}, random_covariance(rng), 120);
    const Eigen::Matrix3d old_info = old_model.covariance.inverse(), new_info = new_model.covariance.inverse();
    const Eigen::Matrix3d covariance = (old_info + new_info).inverse();
    const Eigen::Vector3d mean = covariance * (old_info * old_model.mean + new_info * new_model.mean);
    const color::GaussianModel merged = merge_gaussian(old_model, new_model);
    EXPECT_LT((merged.mean - mean).norm(), 1e-9 * (1 + mean.norm())) << trial;
    EXPECT_LT((merged.covariance - covariance).norm(), 1e-9 * covariance.norm()) << trial;
    EXPECT_EQ(merged.covariance, merged.covariance.transpose());
    EXPECT_EQ(merged.sample_count, 620);
    // The product is narrower than either factor: Σ_old − Σ and Σ_new − Σ are positive semi-definite.
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(old_model.covariance - merged.covariance).eigenvalues().minCoeff(), -1e-9);
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(new_model.covariance - merged.covariance).eigenvalues().minCoeff(), -1e-9);
  }
}

TEST(MergeGaussian, HandComputedDiagonalCase) {
  // Per axis: σ² = σ1²σ2²/(σ1²+σ2²), μ = (σ2² μ1 + σ1² μ2)/(σ1²+σ2²). With σ1² = 4, σ2² = 12 on Y:
  // K = 4/16 = ¼, μ = 100 + ¼·(120 − 100) = 105, σ² = ¾·4 = 3. Equal variances (9, 9) halve and average.
  const color::GaussianModel merged =
      merge_gaussian(gaussian({100, 50, 200}, Eigen::Vector3d(4, 9, 1).asDiagonal(), 10),
                     gaussian({120, 60, 200}, Eigen::Vector3d(12, 9, 1).asDiagonal(), 30));
  EXPECT_NEAR(merged.mean.x(), 105, 1e-12);
  EXPECT_NEAR(merged.mean.y(), 55, 1e-12);
  EXPECT_NEAR(merged.mean.z(), 200, 1e-12);
  EXPECT_NEAR(merged.covariance(0, 0), 3, 1e-12);
  EXPECT_NEAR(merged.covariance(1, 1), 4.5, 1e-12);
  EXPECT_NEAR(merged.covariance(2, 2), 0.5, 1e-12);
  EXPECT_NEAR(merged.covariance(0, 1), 0, 1e-12);
  EXPECT_EQ(merged.sample_count, 40);
}

TEST(MergeGaussian, RejectsCovariancesThatAreNotPositiveDefinite) {
  const Eigen::Matrix3d singular = Eigen::Vector3d(1, 0, 1).asDiagonal();
  EXPECT_THROW(merge_gaussian(gaussian({0, 0, 0}, singular, 1), gaussian({0, 0, 0}, -singular, 1)),
               std::invalid_argument);
}

color::HistogramModel histogram(int bins, std::vector<double> counts, double samples) {
  return {bins, std::move(counts), samples};
}

TEST(MergeHistogram, HandComputedEq6) {
  // 1 bin per channel is 1 cell; use 2 bins per channel (8 cells), data in the first three.
  // old: counts (6, 2, 0, …), 8 samples → p_old = (¾, ¼, 0); new: (0, 1, 1), 2 samples → p_new = (0, ½, ½).
  // w_old = 8/10, w_new = 2/10: p_avg = (0.6, 0.3, 0.1); hist_up = p_avg · (8 + 2) = (6, 3, 1) — the sum of counts.
  const auto merged = merge_histogram(histogram(2, {6, 2, 0, 0, 0, 0, 0, 0}, 8), histogram(2, {0, 1, 1, 0, 0, 0, 0, 0}, 2));
  EXPECT_EQ(merged.bins_per_channel, 2);
  const std::vector<double> expected = {6, 3, 1, 0, 0, 0, 0, 0};
  ASSERT_EQ(merged.counts.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(merged.counts[i], expected[i], 1e-12) << i;
  EXPECT_EQ(merged.sample_count, 10);
}

TEST(MergeHistogram, EqualSampleMergeOfNormalisedHistogramsAveragesThem) {
  // Both normalised (sum 1) and from 1000 pixels each: w = ½, p_avg = the average, hist_up = 2 · p_avg.
  const auto merged = merge_histogram(histogram(2, {0.5, 0.5, 0, 0, 0, 0, 0, 0}, 1000),
                                      histogram(2, {0, 0.2, 0.8, 0, 0, 0, 0, 0}, 1000));
  const std::vector<double> average = {0.25, 0.35, 0.4, 0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < average.size(); ++i) EXPECT_NEAR(merged.counts[i] / 2.0, average[i], 1e-12) << i;
  EXPECT_EQ(merged.sample_count, 2000);
}

TEST(MergeHistogram, WeightsComeFromSampleCountsNotCountScale) {
  // Normalised old (sum 1) from 300 pixels, normalised new from 100: w_old = ¾; scale = 1 + 1 = 2.
  const auto merged = merge_histogram(histogram(2, {1, 0, 0, 0, 0, 0, 0, 0}, 300), histogram(2, {0, 1, 0, 0, 0, 0, 0, 0}, 100));
  EXPECT_NEAR(merged.counts[0], 1.5, 1e-12);
  EXPECT_NEAR(merged.counts[1], 0.5, 1e-12);
}

TEST(MergeHistogram, AnEmptySideAddsNothingAndBadShapesAreRejected) {
  const auto old_model = histogram(2, {3, 1, 0, 0, 0, 0, 0, 0}, 4);
  const auto merged = merge_histogram(old_model, histogram(2, std::vector<double>(8, 0.0), 0));
  EXPECT_EQ(merged.counts, old_model.counts);
  EXPECT_EQ(merged.sample_count, 4);
  EXPECT_THROW(merge_histogram(old_model, histogram(3, std::vector<double>(27, 1.0), 27)), std::invalid_argument);
  EXPECT_THROW(merge_histogram(old_model, histogram(2, std::vector<double>(5, 1.0), 5)), std::invalid_argument);
  EXPECT_THROW(merge_histogram(histogram(2, std::vector<double>(8, 0.0), 0), histogram(2, std::vector<double>(8, 0.0), 0)),
               std::invalid_argument);
}

}  // namespace
}  // namespace autocolor::illumination
