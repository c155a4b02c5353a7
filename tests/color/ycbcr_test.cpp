#include "core/color/ycbcr.hpp"

#include <gtest/gtest.h>

namespace autocolor::color {
namespace {

TEST(Ycbcr, PrimariesMatchBt601FullRange) {
  // Pure red: Y = 0.299*255, Cb = 128 - 0.168736*255, Cr = 128 + 0.5*255.
  const Ycc red = rgb_to_ycc({255, 0, 0});
  EXPECT_NEAR(red.y, 76.245, 1e-9);
  EXPECT_NEAR(red.cb, 84.97232, 1e-9);
  EXPECT_NEAR(red.cr, 255.5, 1e-9);
  const Ycc grey = rgb_to_ycc({100, 100, 100});
  EXPECT_NEAR(grey.y, 100.0, 1e-9);
  EXPECT_NEAR(grey.cb, 128.0, 1e-9);
  EXPECT_NEAR(grey.cr, 128.0, 1e-9);
}

TEST(Ycbcr, RoundTripIsIdentityWithinRounding) {
  for (double r = 0; r <= 255; r += 51)
    for (double g = 0; g <= 255; g += 51)
      for (double b = 0; b <= 255; b += 51) {
        const Rgb back = ycc_to_rgb(rgb_to_ycc({r, g, b}));
        EXPECT_NEAR(back.r, r, 1e-3);
        EXPECT_NEAR(back.g, g, 1e-3);
        EXPECT_NEAR(back.b, b, 1e-3);
      }
}

TEST(Ycbcr, ImageRoundTripLosesAtMostTwoLevels) {
  cv::Mat3b bgr(4, 4);
  for (int i = 0; i < 16; ++i) bgr(i / 4, i % 4) = cv::Vec3b(uchar(i * 16), uchar(255 - i * 9), uchar(40 + i * 7));
  const cv::Mat3b back = ycc_image_to_bgr(bgr_image_to_ycc(bgr));
  for (int i = 0; i < 16; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_LE(std::abs(back(i / 4, i % 4)[c] - bgr(i / 4, i % 4)[c]), 2);
}

TEST(Ycbcr, ChromaticitySumsWithBlueToOne) {
  const Chromaticity c = chromaticity({50, 100, 50});
  EXPECT_DOUBLE_EQ(c.r, 0.25);
  EXPECT_DOUBLE_EQ(c.g, 0.5);
}

}  // namespace
}  // namespace autocolor::color
