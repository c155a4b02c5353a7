#include "core/learning/learned_colors.hpp"

#include <random>
#include <variant>

#include <gtest/gtest.h>

#include "tests/support/color_samples.hpp"

namespace autocolor::learning {
namespace {

// A surface seen from one pose, then 15% darker from another: shading moves YCbCr along the line from black
// (0, 128, 128) by about 25 levels, into bins the first view never filled.
const cv::Vec3b kSeen(150, 55, 158);
const cv::Vec3b kSeenDarker(128, 66, 154);  // black + 0.85 (kSeen - black), rounded
const cv::Vec3b kPink(122, 129, 192);

// Tight and Gaussian (the bootstrap keeps the Gaussian), or spread evenly over a box of 4 x 4 x 4 histogram bins
// around kSeen (the histogram fits it better and wins).
std::vector<cv::Vec3b> one_view(bool box_shaped, std::mt19937_64& rng) {
  if (!box_shaped) return testing::gaussian_pixels({150, 55, 158}, testing::isotropic(1.5), 600, rng);
  std::uniform_int_distribution<int> offset(0, 31);
  std::vector<cv::Vec3b> samples(2000);
  for (cv::Vec3b& sample : samples)
    sample = cv::Vec3b(static_cast<uchar>(136 + offset(rng)), static_cast<uchar>(40 + offset(rng)),
                       static_cast<uchar>(144 + offset(rng)));
  return samples;
}

class LearnedColorsAcrossViews : public ::testing::TestWithParam<bool> {};

TEST_P(LearnedColorsAcrossViews, ADarkerViewOfTheSurfaceIsTheColorAndAnotherColorIsNot) {
  std::mt19937_64 rng(11);
  LearnedColors colors;
  const color::ModelChoice& choice = colors.learn(FieldColor::Yellow, one_view(GetParam(), rng), rng);
  ASSERT_EQ(std::holds_alternative<color::HistogramModel>(choice.model), GetParam());
  const color::Label yellow = color::label_of(FieldColor::Yellow);
  EXPECT_EQ(colors.map()->lookup(kSeen), yellow);
  EXPECT_EQ(colors.map()->lookup(kSeenDarker), yellow);
  EXPECT_EQ(colors.map()->lookup(kPink), color::kUnknownLabel);
}

INSTANTIATE_TEST_SUITE_P(GaussianAndHistogram, LearnedColorsAcrossViews, ::testing::Bool());

TEST(ViewPrior, SpreadsAlongTheLineFromBlackAndByTheChromaSd) {
  const FitOptions options;
  const Eigen::Vector3d levels(200, 128, 128);  // a neutral gray: the line from black is the Y axis
  const Eigen::Matrix3d prior = view_prior_covariance(levels, options);
  EXPECT_NEAR(prior(0, 0), std::pow(options.shading_sd_share * 200, 2), 1e-9);
  EXPECT_NEAR(prior(1, 1), std::pow(options.view_chroma_sd, 2), 1e-9);
  EXPECT_NEAR(prior(2, 2), std::pow(options.view_chroma_sd, 2), 1e-9);
  EXPECT_NEAR(prior(0, 1), 0, 1e-9);
}

}  // namespace
}  // namespace autocolor::learning
