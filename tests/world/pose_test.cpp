#include "core/world/pose.hpp"

#include <random>

#include <gtest/gtest.h>

#include "tests/support/pose_matchers.hpp"

namespace autocolor::world {
namespace {

using test::PoseNear;

TEST(Pose, NormalizeAngleWrapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(normalize_angle(3 * std::numbers::pi), std::numbers::pi);
  EXPECT_DOUBLE_EQ(normalize_angle(-std::numbers::pi), std::numbers::pi);
  EXPECT_NEAR(normalize_angle(deg_to_rad(370)), deg_to_rad(10), 1e-12);
}

TEST(Pose, ComposeMatchesHandComputedCase) {
  // Facing +y at (1000, 0), then 100 mm forward and 50 mm left: ends at (950, 100) facing -x.
  EXPECT_THAT(compose({1000, 0, std::numbers::pi / 2}, {100, 50, std::numbers::pi / 2}),
              PoseNear(Pose2D{950, 100, std::numbers::pi}, 1e-9, 1e-12));
}

TEST(Pose, BetweenInvertsComposeOverRandomPoses) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> position(-3000, 3000), angle(-3.1, 3.1);
  for (int i = 0; i < 1000; ++i) {
    const Pose2D a{position(rng), position(rng), angle(rng)}, b{position(rng), position(rng), angle(rng)};
    EXPECT_THAT(compose(b, between(a, b)), PoseNear(a, 1e-8, 1e-12));
  }
}

TEST(Pose, RangeBearingOfPointAheadLeft) {
  const RangeBearing seen = range_bearing({0, 0, std::numbers::pi / 2}, {-300, 400});
  EXPECT_DOUBLE_EQ(seen.range, 500);
  EXPECT_NEAR(seen.bearing, std::atan2(300, 400), 1e-12);
}

}  // namespace
}  // namespace autocolor::world
