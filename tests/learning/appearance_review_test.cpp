#include "core/learning/appearance_review.hpp"

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/learning/learned_colors.hpp"
#include "tests/support/color_samples.hpp"

namespace autocolor::learning {
namespace {

// Heldout-9's pink beacon band in its ground-truth frames: the side the low sun lights, and the side turned away.
// From grey their chroma is (18, 70) and (2, 44): 11.8 degrees apart in hue (16-17 between the samples a session
// takes of each), 1.64 times the magnitude. A model
// learned on the shaded side (its shading prior reaches 3.8 sds along the line from black, but the lit side is
// 23 levels across it) misses the lit side.
const Eigen::Vector3d kLitPink(165, 146, 198), kShadedPink(80, 130, 172);
const Eigen::Vector3d kBallOrange(125, 80, 190);  // (-48, 62) from grey: 40.3 degrees from the shaded pink
const Eigen::Vector3d kGreyWall(150, 130, 132);   // 2.8 levels from grey: no hue

std::vector<cv::Vec3b> pixels_at(const Eigen::Vector3d& mean, std::mt19937_64& rng, std::size_t count = 200) {
  return testing::gaussian_pixels(mean, testing::isotropic(1.5), count, rng);
}

ExtractionResult anchored_view(std::vector<cv::Vec3b> samples) {
  ExtractionResult view;
  view.rejection = Rejection::None;
  view.anchored = true;
  view.margin_x_px = view.margin_y_px = 2;
  view.samples = std::move(samples);
  return view;
}

class AppearanceReview : public ::testing::Test {
 protected:
  void SetUp() override { colors.learn(FieldColor::Pink, shaded, rng); }
  std::mt19937_64 rng{5};
  std::vector<cv::Vec3b> shaded = pixels_at(kShadedPink, rng);
  LearnedColors colors;
  ReviewOptions options;
};

TEST_F(AppearanceReview, TheLitSideOfAShadedBandIsANewAppearanceOfItsColor) {
  const AppearanceCheck check =
      check_appearance(anchored_view(pixels_at(kLitPink, rng)), FieldColor::Pink, *colors.map(), shaded, options);
  EXPECT_TRUE(check.registered);
  EXPECT_LT(check.coverage, 0.05);
  EXPECT_NEAR(check.hue_difference_deg, 11.8, 1.0);
  EXPECT_NEAR(check.chroma_ratio, 1.64, 0.05);
  EXPECT_TRUE(check.new_appearance) << check.message;
}

TEST_F(AppearanceReview, OnceLearnedTooTheLitSideIsNothingNew) {
  const std::vector<cv::Vec3b> lit = pixels_at(kLitPink, rng);
  std::vector<cv::Vec3b> both = shaded;
  both.insert(both.end(), lit.begin(), lit.end());
  colors.learn(FieldColor::Pink, both, rng);
  const AppearanceCheck check =
      check_appearance(anchored_view(pixels_at(kLitPink, rng)), FieldColor::Pink, *colors.map(), shaded, options);
  EXPECT_GT(check.coverage, 0.9);
  EXPECT_FALSE(check.new_appearance);
}

TEST_F(AppearanceReview, AViewTheMapAlreadyCallsTheColorIsNothingNew) {
  const AppearanceCheck check =
      check_appearance(anchored_view(pixels_at(kShadedPink, rng)), FieldColor::Pink, *colors.map(), shaded, options);
  EXPECT_GT(check.coverage, 0.9);
  EXPECT_NEAR(check.hue_difference_deg, 0, 1.0);
  EXPECT_FALSE(check.new_appearance);
}

TEST_F(AppearanceReview, AnotherHueOrNoHueIsNotTheColor) {
  const AppearanceCheck orange =
      check_appearance(anchored_view(pixels_at(kBallOrange, rng)), FieldColor::Pink, *colors.map(), shaded, options);
  EXPECT_NEAR(orange.hue_difference_deg, 40.3, 1.0);
  EXPECT_FALSE(orange.new_appearance);
  const AppearanceCheck grey =
      check_appearance(anchored_view(pixels_at(kGreyWall, rng)), FieldColor::Pink, *colors.map(), shaded, options);
  EXPECT_FALSE(grey.new_appearance);
}

TEST_F(AppearanceReview, AViewPlacedOnlyByThePoseOrByAWideMarginIsNotTrusted) {
  ExtractionResult view = anchored_view(pixels_at(kLitPink, rng));
  view.anchored = false;
  view.view_registered = true;
  EXPECT_FALSE(check_appearance(view, FieldColor::Pink, *colors.map(), shaded, options).new_appearance);
  view.view_registered = false;
  view.blob_registered = true;
  EXPECT_TRUE(check_appearance(view, FieldColor::Pink, *colors.map(), shaded, options).new_appearance);
  view.margin_x_px = options.max_margin_px + 1;
  EXPECT_FALSE(check_appearance(view, FieldColor::Pink, *colors.map(), shaded, options).new_appearance);
}

TEST(ReviewOptions, NamesWhatIsWrong) {
  EXPECT_EQ(ReviewOptions{}.validation_error(), "");
  ReviewOptions options;
  options.min_chroma_ratio = 2;
  options.max_chroma_ratio = 1;
  EXPECT_EQ(options.validation_error(), "chroma ratios must satisfy 0 < min <= max");
  ReviewOptions looks;
  looks.closing_looks = -1;
  EXPECT_NE(looks.validation_error().find("closing_looks"), std::string::npos);
}

}  // namespace
}  // namespace autocolor::learning
