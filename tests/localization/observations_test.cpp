#include "core/localization/observations.hpp"

#include <gtest/gtest.h>

namespace autocolor::localization {
namespace {

vision::Detection detection_of(int object, double confidence, bool cut_at_side) {
  vision::Detection detection;
  detection.object_index = object;
  detection.confidence = confidence;
  detection.cut_at_side = cut_at_side;
  detection.measurement = {1500, 0.2};
  detection.range_sd_mm = 30;
  return detection;
}

// Landmarks become observations with their known positions; the ball does not, nor a detection too unsure or
// cut at the image's side or hidden there by a nearer object (its bearing is the visible part's, not the
// landmark's centre).
TEST(LandmarkObservations, KeepOnlyLandmarksSeenWholeEnoughAndSureEnough) {
  world::FieldStructure field;
  field.objects.resize(3);
  field.objects[0].position = {1350, 1950};
  field.objects[1].position = {2850, 0};
  field.objects[1].kind = world::ObjectKind::Goal;
  field.objects[2].kind = world::ObjectKind::Ball;
  field.objects[2].is_landmark = false;
  vision::FrameObjects objects;
  objects.detections = {detection_of(0, 0.9, false), detection_of(1, 0.9, true), detection_of(2, 0.9, false),
                        detection_of(1, 0.1, false)};
  std::vector<LandmarkObservation> observations;
  landmark_observations(objects, field, observations);
  ASSERT_EQ(observations.size(), 1u);
  EXPECT_EQ(observations[0].landmark_mm, field.objects[0].position);
  EXPECT_DOUBLE_EQ(observations[0].range_mm, 1500);
  EXPECT_DOUBLE_EQ(observations[0].bearing_rad, 0.2);
  objects.detections[1].cut_at_side = false;
  objects.detections[1].hidden_at_side = true;
  landmark_observations(objects, field, observations);
  EXPECT_EQ(observations.size(), 1u);
  objects.detections[1].hidden_at_side = false;
  landmark_observations(objects, field, observations);
  EXPECT_EQ(observations.size(), 2u);
}

}  // namespace
}  // namespace autocolor::localization
