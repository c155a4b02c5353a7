#include "core/learning/internal/chroma_blob.hpp"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace autocolor::learning::internal {
namespace {

// A 60 x 40 gray frame (the background) with a blue box of two faces, the right one 40% darker: shading
// scales the chroma too, so its Cb - 128 and Cr - 128 are 60% of the lit face's.
struct Scene {
  color::YccImage frame = color::YccImage(40, 60, cv::Vec3b(110, 126, 130));
  cv::Rect lit{10, 10, 15, 20}, shaded{25, 10, 10, 20};
  cv::Mat1b everywhere = cv::Mat1b(40, 60, static_cast<std::uint8_t>(255));

  Scene() {
    frame(lit).setTo(cv::Vec3b(80, 178, 78));                             // chroma (50, -50)
    frame(shaded).setTo(cv::Vec3b(48, 128 + 30, 128 - 30));               // 60% of it
    frame(cv::Rect(45, 10, 10, 20)).setTo(cv::Vec3b(170, 60, 150));       // a yellow object beside it
  }
  cv::Mat1b region(const cv::Rect& box) const {
    cv::Mat1b mask(frame.size(), static_cast<std::uint8_t>(0));
    mask(box).setTo(255);
    return mask;
  }
};

TEST(ChromaBlob, BothFacesOfABoxAreOneBlobAndNothingElseIs) {
  const Scene scene;
  // The prediction is 6 px off to the right: its middle still lies on the box.
  const auto blob = chroma_blob(scene.frame, scene.region({16, 10, 25, 20}), scene.everywhere, {});
  ASSERT_TRUE(blob);
  EXPECT_EQ(cv::countNonZero(*blob), 25 * 20);
  EXPECT_EQ(cv::countNonZero((*blob)(cv::Rect(10, 10, 25, 20))), 25 * 20);
}

TEST(ChromaBlob, PixelsNotAllowedAreLeftOut) {
  const Scene scene;
  cv::Mat1b allowed = scene.everywhere.clone();
  allowed(cv::Rect(10, 10, 5, 20)).setTo(0);  // a known color says these are something else
  const auto blob = chroma_blob(scene.frame, scene.region(scene.lit | scene.shaded), allowed, {});
  ASSERT_TRUE(blob);
  EXPECT_EQ(cv::countNonZero(*blob), 20 * 20);
}

TEST(ChromaBlob, AGrayOrAMixedCoreGivesNothing) {
  const Scene scene;
  // On the gray background: no hue to follow.
  EXPECT_FALSE(chroma_blob(scene.frame, scene.region({0, 0, 8, 8}), scene.everywhere, {}));
  // The middle of the prediction (columns 18-25) half on blue, half on yellow: it is not one surface.
  color::YccImage split = scene.frame.clone();
  split(cv::Rect(22, 10, 13, 20)).setTo(cv::Vec3b(170, 60, 150));
  EXPECT_FALSE(chroma_blob(split, scene.region(scene.lit | scene.shaded), scene.everywhere, {}));
  // Nothing of the region allowed.
  EXPECT_FALSE(chroma_blob(scene.frame, scene.region(scene.lit), cv::Mat1b(40, 60, static_cast<std::uint8_t>(0)), {}));
  // The core mostly on a known color: the few unknown pixels left in it say nothing.
  cv::Mat1b mostly_known = scene.everywhere.clone();
  mostly_known(cv::Rect(10, 10, 13, 20)).setTo(0);  // 5 of the core's 8 columns
  EXPECT_FALSE(chroma_blob(scene.frame, scene.region(scene.lit | scene.shaded), mostly_known, {}));
}

}  // namespace
}  // namespace autocolor::learning::internal
