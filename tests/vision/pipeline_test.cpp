#include "core/vision/pipeline.hpp"

#include <random>

#include <gtest/gtest.h>

#include "tests/support/label_scene.hpp"
#include "tests/support/synthetic_colors.hpp"

namespace autocolor::vision {
namespace {

TEST(VisionPipeline, FromCameraFrameGivesTheSameObjectsAsFromItsTrueLabels) {
  const world::FieldStructure field = test::legged_league_field();
  const world::CameraIntrinsics intrinsics;
  const color::ColorMap map = test::nearest_color_map();
  ASSERT_TRUE(labels_follow_field_colors(map));
  VisionPipeline from_frame(field, intrinsics), from_labels(field, intrinsics);
  std::mt19937_64 rng(3);
  int compared = 0;
  for (double heading = -3; heading < 3; heading += 0.25) {
    const world::HeadAngles head{0.3, -0.15};
    const auto scene = test::render_label_scene(field, intrinsics, world::camera_pose({-300, 200, heading}, head));
    // Noise well inside the map's radius: segmentation is exact, so everything downstream must agree.
    const auto& a = from_frame.process(test::paint_labels(scene.labels, 5, rng), map, head);
    const auto& b = from_labels.process_labels(scene.labels, head);
    ASSERT_EQ(a.detections.size(), b.detections.size());
    for (std::size_t i = 0; i < a.detections.size(); ++i) {
      EXPECT_EQ(a.detections[i].object_index, b.detections[i].object_index);
      EXPECT_DOUBLE_EQ(a.detections[i].measurement.range, b.detections[i].measurement.range);
      ++compared;
    }
  }
  EXPECT_GT(compared, 10);
}

TEST(VisionPipeline, RejectsAFrameOfTheWrongSize) {
  VisionPipeline pipeline(test::legged_league_field());
  const color::ColorMap map = test::nearest_color_map(5);
  EXPECT_THROW(pipeline.process(color::YccImage(100, 100), map, {}), std::invalid_argument);
}

}  // namespace
}  // namespace autocolor::vision
