#include "core/learning/internal/anchor.hpp"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace autocolor::learning::internal {
namespace {

cv::Mat1b mask_of(std::initializer_list<cv::Rect> boxes) {
  cv::Mat1b mask(120, 160, static_cast<std::uint8_t>(0));
  for (const cv::Rect& box : boxes) mask(box).setTo(255);
  return mask;
}

// A 40 x 20 px prediction; the frame shows the part 3 px right and 2 px up of it.
const cv::Rect kPredicted{50, 60, 40, 20};
const cv::Rect kSeen = kPredicted + cv::Point(3, -2);

// The registration moves the prediction onto kSeen without scaling it.
void expect_seen_offset(const std::optional<Registration>& registration) {
  ASSERT_TRUE(registration);
  EXPECT_DOUBLE_EQ(registration->x.scale, 1);
  EXPECT_DOUBLE_EQ(registration->y.scale, 1);
  EXPECT_DOUBLE_EQ(registration->x.offset, 3);
  EXPECT_DOUBLE_EQ(registration->y.offset, -2);
}

TEST(RegisterByAnchor, ABlobOfThePredictedSizeShiftsTheRegionByItsOffset) {
  expect_seen_offset(register_by_anchor(mask_of({kPredicted}), mask_of({kSeen}), {}));
}

TEST(RegisterByAnchor, ABlobGrownOntoATouchingLookAlikeStretchesTheRegionUnlessThePoseBoundsItsScale) {
  // Something of the same chroma touches the part's right and top edges (a box behind a goal): the blob's box
  // is 40 + 20 px wide and 20 + 10 px high.
  const cv::Rect behind{kSeen.x + 20, kSeen.y - 10, 40, 15};
  const cv::Mat1b observed = mask_of({kSeen, behind});

  // Unbounded, the two edges stretch the region over the look-alike: x scale 60 / 40, y scale 30 / 20.
  const auto stretched = register_by_anchor(mask_of({kPredicted}), observed, {});
  ASSERT_TRUE(stretched);
  EXPECT_DOUBLE_EQ(stretched->x.scale, 60.0 / 40);
  EXPECT_DOUBLE_EQ(stretched->y.scale, 30.0 / 20);

  // With the scale bounded to 1 ± 0.1, each axis keeps the predicted size and aligns the edge that moved least:
  // the left edge (3 px) and the bottom edge (-2 px), the part's own offset.
  AnchorOptions bounded;
  bounded.max_scale_error = 0.1;
  expect_seen_offset(register_by_anchor(mask_of({kPredicted}), observed, bounded));
}

TEST(RegisterByAnchor, ABlobFarNarrowerThanThePredictionIsSomethingElseEvenWhenThePoseBoundsTheScale) {
  // A keeper 14 px wide and a little taller stands in the middle of a goal predicted 40 px wide: scale 0.35 on x,
  // below min_scale (0.6). Bounded, it was aligned by its left edge, 13 px right of the goal's, and the goal
  // learned the keeper's color.
  const cv::Mat1b keeper = mask_of({{kPredicted.x + 13, kPredicted.y - 2, 14, 26}});
  AnchorOptions bounded;
  bounded.max_scale_error = 0.1;
  EXPECT_FALSE(register_by_anchor(mask_of({kPredicted}), keeper, bounded));
  EXPECT_FALSE(register_by_anchor(mask_of({kPredicted}), keeper, {}));
}

TEST(RegisterByAnchor, AScaleWithinTheBoundIsStillTaken) {
  // The part 5% wider than predicted (the robot 5% nearer than it believes): 42 px wide from column 49.
  AnchorOptions bounded;
  bounded.max_scale_error = 0.1;
  const auto registration = register_by_anchor(mask_of({kPredicted}), mask_of({{49, 60, 42, 20}}), bounded);
  ASSERT_TRUE(registration);
  EXPECT_DOUBLE_EQ(registration->x.scale, 42.0 / 40);
  EXPECT_NEAR(registration->x.offset, 49 - 42.0 / 40 * 50, 1e-9);
}

}  // namespace
}  // namespace autocolor::learning::internal
