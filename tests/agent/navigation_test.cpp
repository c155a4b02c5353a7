#include "core/agent/navigation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "core/agent/localizing_robot.hpp"
#include "tests/support/pose_matchers.hpp"
#include "tests/support/scripted_legs.hpp"

namespace autocolor::agent {
namespace {

using test::PoseNear;
using test::quiet_filter;
using test::ScriptedLegs;

TEST(WalkTo, ReachesAnAbsoluteTargetWithOnePlanWhenTheLegsDoWhatTheyAreTold) {
  const world::Pose2D start{-1000, 500, 0.3}, target{800, -400, -1.9};
  ScriptedLegs legs(start);
  LocalizingRobot robot(legs, world::FieldStructure{}, quiet_filter());
  std::mt19937_64 rng(3);
  robot.start_at(start, rng);
  NavigationOptions options;
  options.replan_period_s = 1000;  // only re-plan when the legs stop
  const WalkResult result = walk_to(robot, target, nullptr, options, rng);
  EXPECT_EQ(result.outcome, WalkOutcome::Arrived);
  EXPECT_EQ(result.plans, 1u);
  EXPECT_THAT(legs.pose(), PoseNear(target, options.arrival_distance_mm, options.arrival_angle_rad));
  EXPECT_THAT(result.believed_pose, PoseNear(legs.pose(), 10, 0.01));
  // 2 m at 200 mm/s: about 10 s of robot time.
  const double distance = std::hypot(target.x - start.x, target.y - start.y);
  EXPECT_NEAR(result.finished_s - result.started_s, distance / 200.0, 0.5);
  // The head swept the whole scan while walking.
  EXPECT_NEAR(legs.max_pan(), options.scan.amplitude_rad, 0.05);
  EXPECT_NEAR(legs.min_pan(), -options.scan.amplitude_rad, 0.05);
}

TEST(WalkTo, RePlansFromTheEstimateUntilThereWhenEachWalkFallsShort) {
  const world::Pose2D start{0, 0, 0}, target{1500, 600, 1.0};
  ScriptedLegs legs(start, /*executed_share=*/0.5);
  LocalizingRobot robot(legs, world::FieldStructure{}, quiet_filter());
  std::mt19937_64 rng(4);
  robot.start_at(start, rng);
  const NavigationOptions options;
  const WalkResult result = walk_to(robot, target, nullptr, options, rng);
  EXPECT_EQ(result.outcome, WalkOutcome::Arrived);
  // Each plan covers half of what is left: 1616 mm → 40 mm takes at least log2(1616 / 40) ≈ 5.3 plans.
  EXPECT_GE(result.plans, 6u);
  EXPECT_THAT(legs.pose(), PoseNear(target, options.arrival_distance_mm + 10, options.arrival_angle_rad + 0.01));
}

TEST(WalkTo, GoesAroundAnObjectInTheWayKeepingTheClearance) {
  // A 300 × 1200 mm goal across the straight line from start to target.
  world::FieldStructure field;
  field.objects.push_back({.id = "goal", .kind = world::ObjectKind::Goal, .position = {0, 0}, .bands = {}, .width_mm = 1200,
                           .depth_mm = 300, .height_mm = 300, .facing_rad = 0});
  const world::Footprint goal = world::obstacle_footprints(field).at(0);
  const world::Pose2D start{-1200, 100, 0}, target{1200, -100, 0};
  ScriptedLegs legs(start);
  LocalizingRobot robot(legs, field, quiet_filter());
  std::mt19937_64 rng(6);
  robot.start_at(start, rng);
  const NavigationOptions options;
  double nearest = std::numeric_limits<double>::infinity();
  const WalkResult result = walk_to(robot, target, nullptr, options, rng, [&](const LocalizedFrame&) {
    nearest = std::min(nearest, goal.distance_to(legs.pose().position()));
  });
  EXPECT_EQ(result.outcome, WalkOutcome::Arrived);
  EXPECT_THAT(legs.pose(), PoseNear(target, options.arrival_distance_mm, options.arrival_angle_rad));
  EXPECT_GE(nearest, options.route.clearance_mm - 5);  // a frame's step of 7 mm cuts a corner's chord
  EXPECT_GE(result.plans, 3u);  // a leg to each of two corners, then the target
}

TEST(WalkTo, StopsWhenTheTimeRunsOutByTheRobotsClock) {
  ScriptedLegs legs({0, 0, 0}, 1.0, /*legs_work=*/false);
  LocalizingRobot robot(legs, world::FieldStructure{}, quiet_filter());
  std::mt19937_64 rng(5);
  robot.start_at({0, 0, 0}, rng);
  NavigationOptions options;
  options.max_walk_s = 4;
  const WalkResult result = walk_to(robot, {1000, 0, 0}, nullptr, options, rng);
  EXPECT_EQ(result.outcome, WalkOutcome::TimedOut);
  EXPECT_NEAR(result.finished_s - result.started_s, 4.0, 1.0 / 30 + 1e-9);
  EXPECT_FALSE(legs.is_walking());
  EXPECT_GE(legs.walks(), 4);  // re-planned every second while nothing happened
}

TEST(WalkTo, RefusesInvalidOptions) {
  ScriptedLegs legs({0, 0, 0});
  LocalizingRobot robot(legs, world::FieldStructure{});
  std::mt19937_64 rng(6);
  NavigationOptions options;
  options.replan_period_s = 0;
  EXPECT_THROW(walk_to(robot, {}, nullptr, options, rng), std::invalid_argument);
}

TEST(StandAndScan, StandsForTheDurationOfRobotTimeSweepingTheHead) {
  ScriptedLegs legs({0, 0, 0});
  LocalizingRobot robot(legs, world::FieldStructure{}, quiet_filter());
  std::mt19937_64 rng(7);
  robot.start_at({0, 0, 0}, rng);
  legs.walk(WalkCommand::relative({500, 0, 0}));
  const HeadScan scan;
  const WalkResult result = stand_and_scan(robot, scan.period_s, nullptr, scan, rng);
  EXPECT_FALSE(legs.is_walking());
  // The frame at the start plus one a 30th of a second until the duration is over.
  EXPECT_NEAR(static_cast<double>(result.frames), 30 * scan.period_s + 1, 1.0);
  EXPECT_THAT(legs.pose(), PoseNear(world::Pose2D{0, 0, 0}, 1e-9, 1e-9));
  EXPECT_NEAR(legs.max_pan(), scan.amplitude_rad, 0.05);
  EXPECT_NEAR(legs.min_pan(), -scan.amplitude_rad, 0.05);
}

TEST(LocalizingRobot, StartDropsOdometryTakenBeforeIt) {
  ScriptedLegs legs({0, 0, 0});
  LocalizingRobot robot(legs, world::FieldStructure{}, quiet_filter());
  std::mt19937_64 rng(8);
  legs.walk(WalkCommand::relative({300, 0, 0}));
  for (int i = 0; i < 60; ++i) legs.next_frame();  // the legs walk 300 mm before the start
  robot.start_at(legs.pose(), rng);
  const LocalizedFrame* step = robot.step(nullptr, rng);
  ASSERT_NE(step, nullptr);
  EXPECT_EQ(step->objects, nullptr);
  EXPECT_TRUE(step->observations.empty());
  EXPECT_THAT(step->estimate.mean, PoseNear(legs.pose(), 5, 0.01));
}

}  // namespace
}  // namespace autocolor::agent
