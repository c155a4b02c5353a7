#include "core/learning/internal/sample_spread.hpp"

#include <algorithm>
#include <array>
#include <iostream>
#include <random>

#include <gtest/gtest.h>

#include "core/color/ycbcr.hpp"
#include "tests/support/color_samples.hpp"

namespace autocolor::learning::internal {
namespace {

const Eigen::Vector3d kBlack(0, 128, 128);
const Eigen::Vector3d kLitFace(150, 55, 158);  // a yellow surface
const Eigen::Vector3d kShadedFace = kBlack + 0.8 * (kLitFace - kBlack);  // the same surface 20% darker

std::vector<cv::Vec3b> mixture(const Eigen::Vector3d& main, const Eigen::Vector3d& other, int other_count,
                               std::mt19937_64& rng) {
  std::vector<cv::Vec3b> samples = testing::gaussian_pixels(main, testing::isotropic(1.0), 700, rng);
  const auto more = testing::gaussian_pixels(other, testing::isotropic(1.0), static_cast<std::size_t>(other_count), rng);
  samples.insert(samples.end(), more.begin(), more.end());
  return samples;
}

// A goal seen obliquely shows its front and a side face: 30% of the pixels 20% darker, 15 levels away in Cb.
// Per channel they were outliers (30%): the face is the same surface lit less.
TEST(RobustSpread, TwoFacesOfOneSurfaceAreOneSurface) {
  std::mt19937_64 rng(4);
  const RobustSpread spread = robust_spread(mixture(kLitFace, kShadedFace, 300, rng), 4, 0.4);
  EXPECT_LT(spread.outlier_share, 0.01);
}

// 30% of the pixels on a gray wall are 30% outliers.
TEST(RobustSpread, AnotherSurfaceIsOutliers) {
  std::mt19937_64 rng(4);
  const RobustSpread spread = robust_spread(mixture(kLitFace, {128, 128, 128}, 300, rng), 4, 0.4);
  EXPECT_NEAR(spread.outlier_share, 0.3, 0.01);
}

// Off the shading line the test stays tight: 14 levels away in Cr only (the robust sd there is about 2).
TEST(RobustSpread, AChromaShiftOffTheShadingLineIsOutliers) {
  std::mt19937_64 rng(4);
  const RobustSpread spread = robust_spread(mixture(kLitFace, kLitFace + Eigen::Vector3d(0, 0, 14), 300, rng), 4, 0.4);
  EXPECT_NEAR(spread.outlier_share, 0.3, 0.01);
}

// Heldout-9's blue goal under a low sun, from (-1796, -1431, 120 deg): its inside lit (138, 192, 27), a side face
// (55, 164, 88) in the fill light alone, 58% of the way to black along the line and 9.3 levels off it in Cb (8% of
// the inside's chroma, 120 levels from grey). With
// the faces' own sds of a level the side face is outliers; the allowances for box faces take it in, and a grey
// wall stays out.
TEST(RobustSpread, FacesLitByDifferentMixesOfTwoLightsAreOneSurface) {
  std::mt19937_64 rng(4);
  const std::vector<cv::Vec3b> faces = mixture({138, 192, 27}, {55, 164, 88}, 300, rng);
  EXPECT_NEAR(robust_spread(faces, 4, 0.4).outlier_share, 0.3, 0.01);
  EXPECT_GT(robust_spread(faces, 4, 0.65).outlier_share, 0.25);  // within reach along the line, not across it
  EXPECT_LT(robust_spread(faces, 4, 0.65, 0.1).outlier_share, 0.01);
  EXPECT_NEAR(robust_spread(mixture({138, 192, 27}, {128, 128, 128}, 300, rng), 4, 0.65, 0.1).outlier_share, 0.3, 0.01);
}

// A surface this camera sees at `linear` (per channel, after the boost) with Gaussian noise of `noise_sd` in linear
// signal, clipped to [0, 1], through the sRGB curve and BT.601.
std::vector<cv::Vec3b> seen_surface(const Eigen::Array3d& linear, double noise_sd, std::size_t count,
                                    const color::CameraResponseModel& camera, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0, noise_sd);
  std::vector<cv::Vec3b> samples;
  for (std::size_t i = 0; i < count; ++i) {
    std::array<double, 3> code{};
    for (int c = 0; c < 3; ++c) code[static_cast<std::size_t>(c)] = camera.encode(static_cast<float>(linear[c] + noise(rng)));
    const color::Ycc ycc = color::rgb_to_ycc({code[0], code[1], code[2]});
    samples.push_back({color::clamp_to_byte(ycc.y), color::clamp_to_byte(ycc.cb), color::clamp_to_byte(ycc.cr)});
  }
  return samples;
}

// A dim green carpet whose red and blue sit just below black: 63% of their samples clip at 0 and the rest
// spread far up the sRGB toe, which the median and MAD call outliers. Taken as censored at the clip, the surface is
// one surface again; a pink patch on it is still outliers.
TEST(CensoredSpread, ASurfaceAtTheBlackClipIsOneSurfaceAndAnotherStaysOut) {
  std::mt19937_64 rng(5);
  const color::CameraResponseModel camera(color::CameraResponse{});
  const std::vector<cv::Vec3b> carpet = seen_surface({-0.002, 0.02, -0.002}, 0.006, 2000, camera, rng);
  const double robust_outliers = robust_spread(carpet, 4, 0.0).outlier_share;
  const std::optional<RobustSpread> censored = censored_spread(carpet, 4, camera, 0.25);
  ASSERT_TRUE(censored.has_value());
  std::cout << "outliers " << robust_outliers << " by the MAD, " << censored->outlier_share << " censored\n";
  EXPECT_GT(robust_outliers, 0.25);
  EXPECT_LT(censored->outlier_share, 0.01);

  std::vector<cv::Vec3b> with_pink = carpet;
  const std::vector<cv::Vec3b> pink = seen_surface({0.12, 0.03, 0.06}, 0.005, 400, camera, rng);
  with_pink.insert(with_pink.end(), pink.begin(), pink.end());
  EXPECT_NEAR(censored_spread(with_pink, 4, camera, 0.25)->outlier_share, 400.0 / 2400, 0.01);

  // Nothing at the clip: no censored test.
  EXPECT_FALSE(censored_spread(seen_surface({0.2, 0.3, 0.1}, 0.005, 500, camera, rng), 4, camera, 0.25).has_value());
}

// Challenge-5's start scan, turned for the lines: fourteen views of white, lines near and far and a pole (Y 140-212,
// a few levels apart in chroma), and one view whose line region had slid onto the yellow goal behind the line: 102
// yellow samples, one surface alone, 3% of the pool. The pool drops that view and keeps every white one.
TEST(AgreeingViews, AViewOfAnotherSurfaceIsDroppedFromThePool) {
  std::mt19937_64 rng(6);
  std::vector<std::vector<cv::Vec3b>> views;
  const std::array<Eigen::Vector3d, 7> whites = {{{196, 136, 122}, {208, 130, 126}, {171, 148, 115}, {204, 132, 125},
                                                  {174, 146, 116}, {140, 132, 125}, {212, 127, 127}}};
  for (const Eigen::Vector3d& white : whites)
    for (int frame = 0; frame < 2; ++frame) views.push_back(testing::gaussian_pixels(white, testing::isotropic(3.0), 250, rng));
  views.push_back(testing::gaussian_pixels({102, 71, 143}, testing::isotropic(1.5), 102, rng));
  const std::size_t yellow = views.size() - 1;
  const std::vector<std::size_t> kept = agreeing_views(views, 4, 0.65, 0.1, 24);
  ASSERT_EQ(kept.size(), whites.size() * 2);
  for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(kept[i], i);
  EXPECT_EQ(std::find(kept.begin(), kept.end(), yellow), kept.end());
  EXPECT_TRUE(agreeing_views(std::vector<std::vector<cv::Vec3b>>{}, 4, 0.65, 0.1, 24).empty());
}

// heldout-14's start scan: the floodlit lines clip to (250, 131, 119), the beacons' poles in the fill alone are
// (116, 142, 118), less than half as bright and 11 levels bluer. The pool's own spread off the shading line is a
// level or two, so by it alone the poles were another surface (white then missed them: recall 0.886 at start 0 in
// Table I, a failure); within one view's allowed chroma spread they are white in another light.
TEST(AgreeingViews, ViewsOfOneSurfaceInAnotherLightStay) {
  std::mt19937_64 rng(7);
  std::vector<std::vector<cv::Vec3b>> views;
  for (int frame = 0; frame < 8; ++frame) views.push_back(testing::gaussian_pixels({250, 131, 119}, testing::isotropic(1.5), 170, rng));
  for (int frame = 0; frame < 4; ++frame) views.push_back(testing::gaussian_pixels({116, 142, 118}, testing::isotropic(1.5), 110, rng));
  EXPECT_EQ(agreeing_views(views, 4, 0.65, 0.1, 0).size(), 8u);
  EXPECT_EQ(agreeing_views(views, 4, 0.65, 0.1, 24).size(), 12u);
}

// One view lit twice as brightly as the rest of the pool (heldout-14's floodlit lines beside its poles in the fill)
// is white in another light. The pool keeps views lit down to 0.35 of its median (its distance from black), so up
// to 1 / 0.35 = 2.9 times as brightly: a view lit three times as brightly is dropped, as one lit 0.3 times is.
TEST(AgreeingViews, AViewLitTwiceAsBrightlyStaysOneThreeTimesAsBrightlyDoesNot) {
  std::mt19937_64 rng(9);
  const Eigen::Vector3d pole(70, 136, 124), black(0, 128, 128);  // three times as bright is not clipped
  const auto lit = [&](double factor) -> Eigen::Vector3d { return black + factor * (pole - black); };
  std::vector<std::vector<cv::Vec3b>> views;
  for (int frame = 0; frame < 6; ++frame) views.push_back(testing::gaussian_pixels(pole, testing::isotropic(1.5), 200, rng));
  views.push_back(testing::gaussian_pixels(lit(2.1), testing::isotropic(1.5), 200, rng));
  views.push_back(testing::gaussian_pixels(lit(0.4), testing::isotropic(1.5), 200, rng));
  EXPECT_EQ(agreeing_views(views, 4, 0.65, 0.1, 24).size(), 8u);
  views.push_back(testing::gaussian_pixels(lit(3.0), testing::isotropic(1.5), 200, rng));
  views.push_back(testing::gaussian_pixels(lit(0.3), testing::isotropic(1.5), 200, rng));
  EXPECT_EQ(agreeing_views(views, 4, 0.65, 0.1, 24), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7}));
}

// heldout-13's dim hall: white fitted on 30 line pixels at (96, 115, 135), sd 4.4 in Y and Cb; the dim yellow goal
// at (68, 90, 146). Along white's shading line the goal is 24 levels darker, within a view's reach; off it 28
// levels in Cb and 13 in Cr, beyond the 24 levels views of one surface may differ by (and the lines are 30 levels
// in Cb off the goal's). A darker view of the lines is one surface with them.
TEST(CouldBeOneSurface, TheDimGoalIsNotAnotherViewOfTheLinesWhite) {
  std::mt19937_64 rng(8);
  const Eigen::Matrix3d line_spread = Eigen::Vector3d(4.4 * 4.4, 4.4 * 4.4, 1.5 * 1.5).asDiagonal();
  const std::vector<cv::Vec3b> lines = testing::gaussian_pixels({96, 115, 135}, line_spread, 30, rng);
  const std::vector<cv::Vec3b> goal = testing::gaussian_pixels({68, 90, 146}, testing::isotropic(1.5), 377, rng);
  const std::vector<cv::Vec3b> shaded_lines = testing::gaussian_pixels({60, 120, 132}, testing::isotropic(2.0), 200, rng);
  EXPECT_FALSE(could_be_one_surface(lines, goal, 4, 0.65, 0.1, 24));
  EXPECT_TRUE(could_be_one_surface(lines, shaded_lines, 4, 0.65, 0.1, 24));
  EXPECT_TRUE(could_be_one_surface(goal, goal, 4, 0.65, 0.1, 0));
}

}  // namespace
}  // namespace autocolor::learning::internal
