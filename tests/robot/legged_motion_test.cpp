#include "robot/sim/legged_motion.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "tests/support/pose_matchers.hpp"

namespace autocolor::sim {
namespace {

constexpr double kDt = 1.0 / 30;

struct WalkResult {
  world::Pose2D odometry, truth;
  double seconds = 0;
};

WalkResult walk(const world::Pose2D& target, std::uint64_t seed) {
  LeggedMotion motion({}, {});
  std::mt19937_64 rng(seed);
  motion.walk(target, rng);
  WalkResult result;
  while (motion.walking() && result.seconds < 60) {
    motion.step(kDt, rng);
    result.seconds += kDt;
  }
  result.odometry = motion.take_odometry();
  result.truth = motion.true_pose();
  return result;
}

TEST(LeggedMotion, OdometryReachesTheTargetAtAnAibosSpeed) {
  const WalkResult result = walk({1000, 0, 0}, 1);
  EXPECT_THAT(result.odometry, test::PoseNear(world::Pose2D{1000, 0, 0}, 10, 0.04));
  EXPECT_GE(result.seconds, 1000.0 / 300);
  EXPECT_LE(result.seconds, 1000.0 / 200);
}

TEST(LeggedMotion, TruePoseErrorGrowsWithDistanceAndTurn) {
  const auto mean_error = [](const world::Pose2D& target) {
    double position = 0, heading = 0;
    for (std::uint64_t seed = 0; seed < 60; ++seed) {
      const WalkResult result = walk(target, seed);
      position += std::hypot(result.truth.x - result.odometry.x, result.truth.y - result.odometry.y);
      heading += std::abs(world::normalize_angle(result.truth.theta - result.odometry.theta));
    }
    return std::pair{position / 60, heading / 60};
  };
  const auto [short_position, short_heading] = mean_error({400, 0, 0});
  const auto [long_position, long_heading] = mean_error({2000, 0, 0});
  const auto [turn_position, turn_heading] = mean_error({0, 0, 2.5});
  EXPECT_GT(short_position, 5);  // never perfect
  EXPECT_GT(long_position, 3 * short_position);
  EXPECT_GT(long_heading, short_heading);
  EXPECT_GT(turn_heading, 0.1);  // ~8% of 2.5 rad
}

TEST(LeggedMotion, TheBodyStopsAtAGoalInTheWayWhileTheLegsMeasureTheWholeWalk) {
  // A 300 mm deep goal across the way 600 mm ahead: its near face is at x = 450, the body's centre stops 110 short.
  const world::Footprint goal{{600, 0}, 0, {150, 400}, 0};
  LeggedMotion motion({}, {}, {}, {goal});
  std::mt19937_64 rng(3);
  motion.walk({1000, 0, 0}, rng);
  for (double seconds = 0; motion.walking() && seconds < 60; seconds += kDt) motion.step(kDt, rng);
  EXPECT_GT(motion.blocked_steps(), 0);
  EXPECT_GE(goal.distance_to(motion.true_pose().position()), GaitOptions{}.body_radius_mm);
  EXPECT_NEAR(motion.true_pose().x, 450 - GaitOptions{}.body_radius_mm, 15);  // one step's reach
  EXPECT_THAT(motion.take_odometry(), test::PoseNear(world::Pose2D{1000, 0, 0}, 10, 0.04));
}

TEST(LeggedMotion, TheBodyStopsAtTheRoomsWall) {
  LeggedMotion motion({0, 0, std::numbers::pi / 2}, {}, {}, {}, {4500, 3500});
  std::mt19937_64 rng(4);
  motion.walk({5000, 0, 0}, rng);
  for (double seconds = 0; motion.walking() && seconds < 60; seconds += kDt) motion.step(kDt, rng);
  EXPECT_GT(motion.blocked_steps(), 0);
  EXPECT_LE(motion.true_pose().y, 3500 - GaitOptions{}.body_radius_mm + 1e-9);
  EXPECT_GT(motion.true_pose().y, 3500 - GaitOptions{}.body_radius_mm - 15);
}

TEST(LeggedMotion, AnObstacleBesideTheWayDoesNotStopTheBody) {
  LeggedMotion blocked({}, {}, {}, {world::Footprint{{500, 300}, 50, Eigen::Vector2d::Zero(), 0}});
  LeggedMotion open({}, {});
  std::mt19937_64 rng_a(3), rng_b(3);
  blocked.walk({1000, 0, 0}, rng_a);
  open.walk({1000, 0, 0}, rng_b);
  for (double seconds = 0; open.walking() && seconds < 60; seconds += kDt) {
    blocked.step(kDt, rng_a);
    open.step(kDt, rng_b);
  }
  EXPECT_EQ(blocked.blocked_steps(), 0);
  EXPECT_THAT(blocked.true_pose(), test::PoseNear(open.true_pose(), 1e-9, 1e-12));
}

TEST(LeggedMotion, HeadTurnsAtALimitedRateAndTheCameraShakesOnlyWhileWalking) {
  LeggedMotion motion({}, {});
  std::mt19937_64 rng(3);
  GaitOptions options;
  motion.point_head({1.5, 0});
  motion.step(0.1, rng);
  EXPECT_NEAR(motion.head().pan, options.head_rate_rad_s * 0.1, 1e-9);
  EXPECT_EQ(motion.jitter().pitch, 0);
  motion.walk({1000, 0, 0}, rng);
  double largest_pitch = 0;
  for (int i = 0; i < 30; ++i) {
    motion.step(kDt, rng);
    largest_pitch = std::max(largest_pitch, std::abs(motion.jitter().pitch));
  }
  EXPECT_GT(largest_pitch, 0.5 * options.jitter_pitch_rad);
  EXPECT_NEAR(motion.head().pan, 1.5, 1e-9);
}

}  // namespace
}  // namespace autocolor::sim
