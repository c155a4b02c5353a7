#include "core/color/display_palette.hpp"

#include <gtest/gtest.h>

#include "core/color/label.hpp"

namespace autocolor::color {
namespace {

TEST(DisplayPalette, FieldColorsAreDistinctAndUnknownIsBlack) {
  for (std::size_t i = 0; i < kFieldColorCount; ++i)
    for (std::size_t j = i + 1; j < kFieldColorCount; ++j)
      EXPECT_NE(display_bgr(kFieldColorNames[i]), display_bgr(kFieldColorNames[j])) << i << " " << j;
  EXPECT_EQ(display_bgr("green"), cv::Vec3b(0, 160, 0));
  EXPECT_EQ(display_bgr("no such color"), cv::Vec3b(128, 128, 128));
  LabelImage labels(1, 3);
  labels(0, 0) = 0;
  labels(0, 1) = kUnknownLabel;
  labels(0, 2) = 1;
  const cv::Mat3b picture = render_labels(labels, std::vector<std::string>{"white", "orange"});
  EXPECT_EQ(picture(0, 0), display_bgr("white"));
  EXPECT_EQ(picture(0, 1), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(picture(0, 2), display_bgr("orange"));
}

}  // namespace
}  // namespace autocolor::color
