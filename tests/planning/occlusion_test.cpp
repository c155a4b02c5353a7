// The FM's occlusion check against the learner's own measure of it: the share of the band's silhouette that
// other objects hide, ray-cast by core/learning's structure view (learning::sample_extraction rejects more
// than 35%). The case: challenge-6's goalkeeper lying sideways 150 mm in front of the yellow goal.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "core/learning/sample_extraction.hpp"
#include "core/learning/structure_view.hpp"
#include "core/planning/learnability.hpp"
#include "tests/planning/default_field.hpp"

namespace autocolor::planning {
namespace {

world::FieldStructure field_with_goalkeeper() {
  world::FieldStructure field = test::default_field();
  field.objects.push_back({.id = "robot-goalie", .kind = world::ObjectKind::Robot, .position = {2550, 0},
                           .bands = {{FieldColor::DarkBlue, 0, 280}}, .width_mm = 180, .depth_mm = 300,
                           .height_mm = 280, .facing_rad = world::deg_to_rad(90)});
  return field;
}

// The share of the band's own silhouette that is not visible in the full scene.
double learner_hidden_share(const world::FieldStructure& field, int object, int band, const world::CameraPose& camera,
                            const world::CameraIntrinsics& intrinsics) {
  const learning::Surface part = learning::Surface::part(object, band);
  const learning::StructureView predicted = learning::render_structure(field, intrinsics, camera);
  const int alone = predicted.silhouette_pixels(part);
  const int seen = cv::countNonZero(predicted.mask_of(part));
  return alone > 0 ? 1.0 - static_cast<double>(seen) / alone : 0.0;
}

TEST(Occlusion, TheFmCallsAGoalHiddenWhereTheLearnerFindsMoreThanItsLimitHidden) {
  const world::FieldStructure field = field_with_goalkeeper();
  const int goal = static_cast<int>(field.find("goal-yellow") - field.objects.data());
  const ViewOptions options;
  const double learner_limit = learning::ExtractionOptions{}.max_occluded_share;
  ASSERT_LT(options.max_hidden_share, learner_limit) << "the FM keeps a margin below the learner's limit";
  int compared = 0, hidden_views = 0, optimistic = 0, conservative = 0;
  double worst_error = 0;
  // Poses 1.2 m from the goal's centre on an arc across the field side, facing it.
  for (double off_axis_deg = -80; off_axis_deg <= 80; off_axis_deg += 5) {
    const double angle = world::deg_to_rad(180 + off_axis_deg);
    const Eigen::Vector2d at = field.objects[goal].position + 1200 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    const world::Pose2D body{at.x(), at.y(), angle - std::numbers::pi};
    const BandView view = view_band(field, goal, 0, body, 0.0, options);
    const world::CameraPose camera = world::camera_pose(body, view.head, {}, options.head_geometry);
    const double hidden = learner_hidden_share(field, goal, 0, camera, options.intrinsics);
    worst_error = std::max(worst_error, std::abs(view.hidden_share - hidden));
    // Between the FM's limit and the learner's either answer is fair: that is the margin.
    const bool too_hidden = hidden > learner_limit, clear = hidden < options.max_hidden_share;
    if (!too_hidden && !clear) continue;
    ++compared;
    hidden_views += too_hidden;
    optimistic += too_hidden && !view.occluded;
    conservative += clear && view.occluded;
    if (too_hidden != view.occluded)
      std::printf("%+.0f deg off the axis: learner %.2f hidden, FM %.2f\n", off_axis_deg, hidden, view.hidden_share);
  }
  std::printf("compared %d views, %d hidden beyond the learner's limit; the FM optimistic in %d, conservative in %d; "
              "its share at most %.3f off the learner's\n", compared, hidden_views, optimistic, conservative, worst_error);
  EXPECT_GE(compared, 20);
  EXPECT_GE(hidden_views, 5);
  // A plan through a pose the learner then rejects fails: never.
  EXPECT_EQ(optimistic, 0);
  // The estimate errs high aslant: measured 0.104 at most (40° off the axis). Nine lines, each blocked or not
  // and ending at the goal's axis, were up to 0.16 high.
  EXPECT_LE(worst_error, 0.12);
  // Measured: 4 of 31, 45-50° off the axis, 22-27% hidden, the FM's 0.30-0.33 at its 0.30. Three sight lines (to
  // the centre and half way to either side) called 14 of 25 occluded that the learner finds at most 22% hidden,
  // every pose 50-80° off the axis.
  EXPECT_LE(conservative, 4);
}

}  // namespace
}  // namespace autocolor::planning
