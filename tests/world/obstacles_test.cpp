#include "core/world/obstacles.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace autocolor::world {
namespace {

// A 300 deep × 800 wide goal at (500, 200), mouth facing +y: across x it spans 800, along y 300.
const Footprint kGoal{{500, 200}, 0, {150, 400}, std::numbers::pi / 2};
const Footprint kBeacon{{-1000, 0}, 50, Eigen::Vector2d::Zero(), 0};

TEST(Footprint, PointDistancesAreTheBoxsAndTheDiscsClosedForms) {
  EXPECT_DOUBLE_EQ(kGoal.distance_to({500, 200}), 0);
  EXPECT_NEAR(kGoal.distance_to({500, 200 + 150 + 70}), 70, 1e-9);      // beyond the back, along its facing
  EXPECT_NEAR(kGoal.distance_to({500 + 400 + 30, 200}), 30, 1e-9);      // beyond a side
  EXPECT_NEAR(kGoal.distance_to({900 + 30, 350 + 40}), 50, 1e-9);      // beyond a corner: hypot(30, 40)
  EXPECT_NEAR(kBeacon.distance_to({-1000, 150}), 100, 1e-9);
  EXPECT_DOUBLE_EQ(kBeacon.distance_to({-1010, 10}), 0);
}

TEST(Footprint, SegmentDistancesAreZeroThroughAndTheNearestEndOrCornerPast) {
  EXPECT_DOUBLE_EQ(kGoal.distance_to({0, 200}, {1000, 200}), 0);  // straight through
  EXPECT_DOUBLE_EQ(kGoal.distance_to({500, 0}, {500, 100}), 0);    // ends inside
  EXPECT_NEAR(kGoal.distance_to({0, 400}, {1000, 400}), 50, 1e-9);  // along the back, 50 beyond it
  EXPECT_NEAR(kGoal.distance_to({1000, 0}, {1000, 500}), 100, 1e-9);  // along a side
  // Past a corner (900, 350) diagonally: the line x + y = 1250 + 100·sqrt(2) lies 100 from it.
  const double offset = 1250 + 100 * std::sqrt(2.0);
  EXPECT_NEAR(kGoal.distance_to({offset - 600, 600}, {offset, 0}), 100, 1e-9);
  EXPECT_NEAR(kBeacon.distance_to({-2000, 100}, {0, 100}), 50, 1e-9);
  EXPECT_NEAR(kBeacon.distance_to({-1200, 0}, {-1100, 0}), 50, 1e-9);  // short of it
}

TEST(Footprint, CornersAroundLieTheClearanceAwayOnEverySide) {
  for (const Footprint& footprint : {kGoal, kBeacon}) {
    const std::vector<Eigen::Vector2d> corners = footprint.corners_around(200);
    ASSERT_EQ(corners.size(), footprint.radius_mm > 0 ? 8u : 4u);
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const Eigen::Vector2d& a = corners[i];
      const Eigen::Vector2d& b = corners[(i + 1) % corners.size()];
      EXPECT_NEAR(footprint.distance_to(a, b), 200, 1e-6) << "side " << i;
    }
  }
}

TEST(ObstacleFootprints, AreTheGoalsBeaconsAndRobotsNotTheBall) {
  FieldStructure field;
  field.objects.push_back({.id = "goal", .kind = ObjectKind::Goal, .position = {2850, 0}, .width_mm = 800,
                           .depth_mm = 300, .height_mm = 300, .facing_rad = std::numbers::pi});
  field.objects.push_back({.id = "ball", .kind = ObjectKind::Ball, .position = {0, 0}, .radius_mm = 42});
  field.objects.push_back({.id = "beacon", .kind = ObjectKind::Beacon, .position = {-1350, 1950}, .radius_mm = 50});
  field.objects.push_back({.id = "robot", .kind = ObjectKind::Robot, .position = {0, 1000}, .width_mm = 180,
                           .depth_mm = 300, .height_mm = 280});
  const std::vector<Footprint> footprints = obstacle_footprints(field);
  ASSERT_EQ(footprints.size(), 3u);
  EXPECT_NEAR(footprints[0].distance_to({2850 - 150 - 10, 0}), 10, 1e-9);  // 300 deep along its facing
  EXPECT_NEAR(footprints[0].distance_to({2850, 400 + 10}), 10, 1e-9);      // 800 wide across it
  EXPECT_NEAR(footprints[1].distance_to({-1350, 1950 - 60}), 10, 1e-9);
  EXPECT_NEAR(footprints[2].distance_to({0, 1000 + 90 + 10}), 10, 1e-9);   // 180 wide across its facing (+x)
  EXPECT_NEAR(distance_to_nearest(footprints, {0, 0}), 1000 - 90, 1e-9);   // the ball is no obstacle
}

}  // namespace
}  // namespace autocolor::world
