// The painted lines seen while the simulated ERS-7 walks: the gait shakes the camera, so a line point's ground
// position is off by about range² / camera height × the shake, the whole frame alike. Measured at the true pose
// with the ground-truth baseline map, on a seeded walk across the default field.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/agent/localizing_robot.hpp"
#include "core/localization/line_map.hpp"
#include "robot/sim/simulated_robot.hpp"
#include "tests/support/sim_baseline_map.hpp"

namespace autocolor::agent {
namespace {

constexpr double kClipMm = 300;  // a point this far from every line is simply wrong: its distance counts as this

scenario::Scenario default_field() {
  return scenario::load_scenario(std::string(AUTOCOLOR_SCENARIO_DIR) + "/default.json");
}

// Legs across the field, each facing a side line or a goal line 1.5-3 m ahead, so that far lines are in view.
const std::vector<world::Pose2D>& walk_targets() {
  static const std::vector<world::Pose2D> targets{{-1500, -800, world::deg_to_rad(60)},
                                                  {1000, 300, world::deg_to_rad(60)},
                                                  {1500, -1000, world::deg_to_rad(-120)},
                                                  {-1200, 600, world::deg_to_rad(170)}};
  return targets;
}

constexpr world::HeadAngles kWalkingHead{0.0, -0.1};  // the learning session's, looking ahead

struct Distances {
  double sum = 0;
  int count = 0;
  void add(double distance_mm) {
    sum += std::min(distance_mm, kClipMm);
    ++count;
  }
  double mean() const { return count ? sum / count : std::numeric_limits<double>::quiet_NaN(); }
};

struct LinePointErrors {
  Distances standing, walking_near, walking_far;
};

LinePointErrors measure_line_points(const scenario::Scenario& scene, const color::ColorMap& map) {
  sim::SimulatedRobotOptions robot_options;
  robot_options.start_pose_index = 2;
  robot_options.seed = 7;
  sim::SimulatedRobot robot(scene, robot_options);
  LocalizingRobot localizer(robot, scene.field);
  std::mt19937_64 rng(1);
  localizer.start_at(robot.true_pose(), rng);
  const localization::LineMap lines(scene.field);
  LinePointErrors errors;
  const double near_mm = 1200, far_mm = 1600, max_mm = 2500;
  const auto measure_frame = [&](bool walking) {
    const LocalizedFrame& step = *localizer.step(&map, rng);
    const world::Pose2D truth = robot.truth().body;
    for (const vision::LinePoint& point : step.objects->line_points) {
      const Eigen::Vector2d field_point = world::compose(truth, {point.ground_mm.x(), point.ground_mm.y(), 0}).position();
      const double range = point.ground_mm.norm(), distance = lines.distance_mm(field_point.x(), field_point.y());
      if (!walking && range <= max_mm) errors.standing.add(distance);
      if (walking && range <= near_mm) errors.walking_near.add(distance);
      if (walking && range >= far_mm && range <= max_mm) errors.walking_far.add(distance);
    }
  };
  robot.set_head(kWalkingHead);
  for (const world::Pose2D& target : walk_targets()) {  // each walk commanded from the truth; then a second standing
    robot.walk(WalkCommand::absolute(target, robot.true_pose()));
    while (robot.is_walking()) measure_frame(true);
    for (int i = 0; i < 30; ++i) measure_frame(false);
  }
  return errors;
}

TEST(WalkingLinePoints, TheGaitShakesFarPointsOffTheLinesAndLeavesNearOnesOnThem) {
  const scenario::Scenario scene = default_field();
  const LinePointErrors errors = measure_line_points(scene, test::train_baseline_map(scene, 30, 1));
  std::printf("mean distance to the nearest line: standing %.1f mm (%d points), walking within 1.2 m %.1f mm (%d), "
              "walking at 1.6-2.5 m %.1f mm (%d)\n",
              errors.standing.mean(), errors.standing.count, errors.walking_near.mean(), errors.walking_near.count,
              errors.walking_far.mean(), errors.walking_far.count);
  ASSERT_GE(errors.standing.count, 200);
  ASSERT_GE(errors.walking_near.count, 200);
  ASSERT_GE(errors.walking_far.count, 200);
  // Measured 4.4, 60.5 and 171.6 mm. Standing, a point is off by the map's and the projection's pixel; walking,
  // the near ones stay within what the filter's standing line noise allows at their range (at least 30 mm + 5% of
  // it), and the far ones are off by more than twice as much, the range² growth that
  // LocalizingRobotOptions::walking_shake_sd_per_mm2 adds to the noise while walking.
  EXPECT_LE(errors.standing.mean(), 15.0);
  EXPECT_LE(errors.walking_near.mean(), 90.0);
  EXPECT_GE(errors.walking_far.mean(), 2 * errors.walking_near.mean());
}

TEST(WalkingLinePoints, ANegativeShakeIsRefused) {
  const scenario::Scenario scene = default_field();
  sim::SimulatedRobot robot(scene);
  LocalizingRobotOptions options;
  options.walking_shake_sd_per_mm2 = -1e-4;
  EXPECT_THROW(LocalizingRobot(robot, scene.field, options), std::invalid_argument);
}

}  // namespace
}  // namespace autocolor::agent
