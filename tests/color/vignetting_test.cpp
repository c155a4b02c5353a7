#include "core/color/vignetting.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace autocolor::color {
namespace {

const cv::Size kSize(208, 160);
const CameraResponseModel kCamera(CameraResponse{0.6});

// The camera written out here, independently of CameraResponseModel: per-channel linear signal times the lens's
// gain at the pixel, plus Gaussian noise, then the boost away from luminance, clipping, sRGB and BT.601.
cv::Vec3b expose(const Eigen::Array3d& linear, const Vignetting& lens, double radius2, double noise_sd,
                 std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, noise_sd);
  Eigen::Array3d signal;
  for (int c = 0; c < 3; ++c) signal[c] = linear[c] * lens.gain(c, radius2) + noise(rng);
  const double light = 0.2126 * signal[0] + 0.7152 * signal[1] + 0.0722 * signal[2];
  Eigen::Array3d code;
  for (int c = 0; c < 3; ++c) {
    const double boosted = std::clamp(signal[c] + 0.6 * (signal[c] - light), 0.0, 1.0);
    code[c] = 255 * (boosted <= 0.0031308 ? 12.92 * boosted : 1.055 * std::pow(boosted, 1 / 2.4) - 0.055);
  }
  const Ycc ycc = rgb_to_ycc({code[0], code[1], code[2]});
  return {clamp_to_byte(ycc.y), clamp_to_byte(ycc.cb), clamp_to_byte(ycc.cr)};
}

YccImage uniform_surface(const Eigen::Array3d& linear, const Vignetting& lens, double noise_sd, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  YccImage frame(kSize);
  for (int row = 0; row < kSize.height; ++row)
    for (int col = 0; col < kSize.width; ++col)
      frame(row, col) = expose(linear, lens, normalized_radius2(kSize, col, row), noise_sd, rng);
  return frame;
}

// The ERS-7's falloff as the simulated camera has it: darker, bluish corners.
Vignetting ers7_lens() { return {Eigen::Array3d(0.30, 0.42, 0.72)}; }

TEST(Vignetting, RadiusIsZeroAtTheCentreAndOneAtTheCorners) {
  EXPECT_NEAR(normalized_radius2(kSize, 103, 79), 0.5 * 0.5 * 2 / (104.0 * 104 + 80 * 80), 1e-12);
  EXPECT_NEAR(normalized_radius2(kSize, 0, 0), (103.5 * 103.5 + 79.5 * 79.5) / (104.0 * 104 + 80 * 80), 1e-12);
}

TEST(Vignetting, TheCornerGainsOfAGraySurfaceAreRecoveredWithinOnePercent) {
  std::vector<YccImage> frames{uniform_surface({0.35, 0.35, 0.35}, ers7_lens(), 0.01, 1),
                               uniform_surface({0.35, 0.35, 0.35}, ers7_lens(), 0.01, 2)};
  std::vector<cv::Mat1b> masks(2, cv::Mat1b(kSize, 255));
  const VignettingEstimate estimate = estimate_vignetting(frames, masks, kCamera);
  ASSERT_TRUE(estimate.ok) << estimate.message;
  EXPECT_EQ(estimate.rings_used, (std::array<int, 3>{8, 8, 8}));
  EXPECT_EQ(estimate.pixels, 2u * 208 * 160);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(estimate.vignetting.corner_gain[c], ers7_lens().corner_gain[c], 0.01) << c;
}

// A green carpet's red is near the boost's clip at 0: where fewer than half a ring's pixels clip, the ring's median
// is still the surface's, so the estimate stays unbiased there (a mean over clipped pixels would not be).
TEST(Vignetting, ACarpetWhoseRedPartlyClipsStillGivesTheGains) {
  const Eigen::Array3d carpet(0.09, 0.20, 0.10);
  const std::vector<YccImage> frames{uniform_surface(carpet, ers7_lens(), 0.004, 3)};
  const std::vector<cv::Mat1b> masks{cv::Mat1b(kSize, 255)};
  const VignettingEstimate estimate = estimate_vignetting(frames, masks, kCamera);
  ASSERT_TRUE(estimate.ok) << estimate.message;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(estimate.vignetting.corner_gain[c], ers7_lens().corner_gain[c], 0.03) << c;
}

TEST(Vignetting, AChannelTheSurfaceClipsEverywhereTakesGreensGain) {
  const std::vector<YccImage> frames{uniform_surface({0.04, 0.20, 0.10}, ers7_lens(), 0.004, 9)};
  const std::vector<cv::Mat1b> masks{cv::Mat1b(kSize, 255)};
  const VignettingEstimate estimate = estimate_vignetting(frames, masks, kCamera);
  ASSERT_TRUE(estimate.ok) << estimate.message;
  EXPECT_EQ(estimate.measured_on, (std::array<int, 3>{-1, 0, 0}));
  EXPECT_EQ(estimate.rings_used[0], 0);
  EXPECT_NE(estimate.message.find("red clipped on every surface"), std::string::npos) << estimate.message;
  EXPECT_EQ(estimate.vignetting.corner_gain[0], estimate.vignetting.corner_gain[1]);
  EXPECT_NEAR(estimate.vignetting.corner_gain[1], 0.42, 0.02);
  EXPECT_NEAR(estimate.vignetting.corner_gain[2], 0.72, 0.02);
}

// A dim hall: the carpet's red and blue clip at 0 in most rings, its green does not. The lines, seen in patches
// (a strip across the image per frame), measure what the carpet cannot; green stays the carpet's, the first surface.
TEST(Vignetting, AChannelTheFirstSurfaceClipsIsMeasuredOnTheNext) {
  const std::vector<YccImage> carpet_frames{uniform_surface({0.004, 0.05, 0.004}, ers7_lens(), 0.004, 10)};
  const std::vector<cv::Mat1b> carpet_masks{cv::Mat1b(kSize, 255)};
  std::vector<YccImage> line_frames;
  std::vector<cv::Mat1b> line_masks;
  for (int f = 0; f < 4; ++f) {
    line_frames.push_back(uniform_surface({0.30, 0.28, 0.26}, ers7_lens(), 0.01, 11 + f));
    cv::Mat1b strip(kSize, 0);
    cv::line(strip, {0, 10 + 45 * f}, {207, 150 - 45 * f}, 255, 6);
    line_masks.push_back(strip);
  }
  const std::vector<UniformSurface> surfaces{{"carpet", carpet_frames, carpet_masks},
                                             {"lines", line_frames, line_masks, 30}};
  const VignettingEstimate carpet_alone = estimate_vignetting(std::span(surfaces).first(1), kCamera);
  ASSERT_TRUE(carpet_alone.ok) << carpet_alone.message;
  ASSERT_EQ(carpet_alone.measured_on, (std::array<int, 3>{-1, 0, -1})) << carpet_alone.message;

  const VignettingEstimate estimate = estimate_vignetting(surfaces, kCamera);
  ASSERT_TRUE(estimate.ok) << estimate.message;
  EXPECT_EQ(estimate.measured_on, (std::array<int, 3>{1, 0, 1})) << estimate.message;
  EXPECT_NE(estimate.message.find("red on lines, green on carpet, blue on lines"), std::string::npos) << estimate.message;
  EXPECT_EQ(estimate.vignetting.corner_gain[1], carpet_alone.vignetting.corner_gain[1]);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(estimate.vignetting.corner_gain[c], ers7_lens().corner_gain[c], 0.03) << c;
}

TEST(Vignetting, TheCorrectionMakesAUniformSurfaceUniform) {
  const YccImage frame = uniform_surface({0.5, 0.45, 0.4}, ers7_lens(), 0.0, 4);
  const VignettingCorrection correction(ers7_lens(), kCamera, kSize);
  YccImage corrected;
  correction.apply(frame, corrected);
  const cv::Vec3b centre = frame(80, 104);
  int worst = 0, worst_before = 0;
  for (int row = 0; row < kSize.height; ++row)
    for (int col = 0; col < kSize.width; ++col)
      for (int c = 0; c < 3; ++c) {
        worst = std::max(worst, std::abs(corrected(row, col)[c] - centre[c]));
        worst_before = std::max(worst_before, std::abs(frame(row, col)[c] - centre[c]));
      }
  EXPECT_LE(worst, 2);  // YCbCr's rounding, twice
  EXPECT_GT(worst_before, 40);
}

TEST(Vignetting, NoFalloffChangesAFrameByAtMostTheRounding) {
  const YccImage frame = uniform_surface({0.5, 0.2, 0.1}, ers7_lens(), 0.02, 5);
  YccImage same;
  VignettingCorrection(Vignetting{}, kCamera, kSize).apply(frame, same);
  double worst = 0;
  for (int row = 0; row < kSize.height; ++row)
    for (int col = 0; col < kSize.width; ++col)
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(double(same(row, col)[c]) - frame(row, col)[c]));
  EXPECT_LE(worst, 2);
}

// A saturated blue's red is clipped at 0 everywhere; dividing its bound by the corner's red gain (0.30) would
// give the corners a red the goal does not have. The clipped channel stays clipped, so Cr stays the centre's.
TEST(Vignetting, AChannelClippedAtZeroStaysClippedSoABlueKeepsItsChroma) {
  const YccImage frame = uniform_surface({0.01, 0.06, 0.45}, ers7_lens(), 0.0, 6);
  ASSERT_TRUE(kCamera.to_linear(frame(80, 104)).clipped_low[0]);
  YccImage corrected;
  VignettingCorrection(ers7_lens(), kCamera, kSize).apply(frame, corrected);
  const cv::Vec3b centre = corrected(80, 104);
  for (const cv::Point corner : {cv::Point(0, 0), cv::Point(207, 159), cv::Point(0, 159)}) {
    EXPECT_NEAR(corrected(corner)[2], centre[2], 3) << corner.x << "," << corner.y;  // Cr
    EXPECT_NEAR(corrected(corner)[1], centre[1], 3) << corner.x << "," << corner.y;  // Cb
  }
}

TEST(Vignetting, ASurfaceBrighteningOutwardsIsRefusedAsNoLens) {
  const std::vector<YccImage> frames{uniform_surface({0.3, 0.3, 0.3}, {Eigen::Array3d(1.6, 1.6, 1.6)}, 0.0, 7)};
  const std::vector<cv::Mat1b> masks{cv::Mat1b(kSize, 255)};
  const VignettingEstimate estimate = estimate_vignetting(frames, masks, kCamera);
  EXPECT_FALSE(estimate.ok);
  EXPECT_TRUE((estimate.vignetting.corner_gain == 1.0).all());
  EXPECT_NE(estimate.message.find("not a lens's falloff"), std::string::npos) << estimate.message;
}

TEST(Vignetting, ASurfaceSeenOnlyNearTheCentreGivesNoEstimate) {
  const std::vector<YccImage> frames{uniform_surface({0.3, 0.3, 0.3}, ers7_lens(), 0.0, 8)};
  cv::Mat1b centre_only(kSize, 0);
  cv::circle(centre_only, {104, 80}, 40, 255, cv::FILLED);
  const std::vector<cv::Mat1b> masks{centre_only};
  const VignettingEstimate estimate = estimate_vignetting(frames, masks, kCamera);
  EXPECT_FALSE(estimate.ok);
  EXPECT_NE(estimate.message.find("too little of the surface"), std::string::npos) << estimate.message;
}

TEST(Vignetting, BadInputIsRefusedByName) {
  const std::vector<YccImage> frames{YccImage(kSize, cv::Vec3b(100, 128, 128))};
  const std::vector<cv::Mat1b> no_masks;
  EXPECT_THROW(estimate_vignetting(frames, no_masks, kCamera), std::invalid_argument);
  const std::vector<cv::Mat1b> small{cv::Mat1b(10, 10, 255)};
  EXPECT_THROW(estimate_vignetting(frames, small, kCamera), std::invalid_argument);
  EXPECT_THROW(estimate_vignetting(std::span<const UniformSurface>(), kCamera), std::invalid_argument);
  VignettingEstimateOptions options;
  options.min_bins = 1;
  const std::vector<cv::Mat1b> masks{cv::Mat1b(kSize, 255)};
  EXPECT_THROW(estimate_vignetting(frames, masks, kCamera, options), std::invalid_argument);
  YccImage out;
  EXPECT_THROW(VignettingCorrection(ers7_lens(), kCamera, kSize).apply(YccImage(10, 10), out), std::invalid_argument);
  EXPECT_THROW(VignettingCorrection({Eigen::Array3d(0.0, 1, 1)}, kCamera, kSize), std::invalid_argument);
  EXPECT_THROW(CameraResponseModel(CameraResponse{-1}), std::invalid_argument);
}

}  // namespace
}  // namespace autocolor::color
