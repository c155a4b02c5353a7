#include "core/learning/internal/sample_spread.hpp"

#include <random>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace autocolor::learning::internal
