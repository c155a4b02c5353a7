#include "core/agent/light_doubt_guard.hpp"

#include <random>

#include <gtest/gtest.h>

#include "tests/support/pose_matchers.hpp"
#include "tests/support/scripted_legs.hpp"

namespace autocolor::agent {
namespace {

using test::PoseNear;

// Without a map the filter is dead reckoning, so a return to the checkpoint must land where the odometry since
// the checkpoint says: a return that dropped that odometry would put the belief back by the whole walk (≈ 600 mm).
TEST(LocalizingRobotCheckpoint, ReturningReplaysTheOdometrySinceTheCheckpoint) {
  const world::Pose2D start{-500, 200, 0.4};
  test::ScriptedLegs legs(start);
  LocalizingRobot localizer(legs, world::FieldStructure{}, test::quiet_filter());
  std::mt19937_64 rng(8);
  localizer.start_at(start, rng);
  legs.walk(WalkCommand::relative({600, 150, 0.8}));
  for (int i = 0; i < 20; ++i) localizer.step(nullptr, rng);
  localizer.set_checkpoint();
  const world::Pose2D at_checkpoint = localizer.believed_pose();
  for (int i = 0; i < 60; ++i) localizer.step(nullptr, rng);
  ASSERT_GT(std::hypot(legs.pose().x - at_checkpoint.x, legs.pose().y - at_checkpoint.y), 300);
  localizer.return_to_checkpoint(rng);
  // The quiet filter's motion noise over ~400 mm averages to a few mm over its particles.
  EXPECT_THAT(localizer.believed_pose(), PoseNear(legs.pose(), 15, 0.02));
}

// The guard's decisions, one 0.5 s test at a time (the trust flag is what the filter's updates depend on).
class LightDoubtGuardTest : public ::testing::Test {
 protected:
  LightDoubtGuardTest() : legs_({0, 0, 0}), localizer_(legs_, world::FieldStructure{}, test::quiet_filter()) {
    localizer_.start_at({0, 0, 0}, rng_);
  }

  // A test `agreeing` tests into a doubt (0: within range), `acted` when the adapter carried the change out.
  bool trusted_after(int agreeing, bool acted = false) {
    localizer_.step(nullptr, rng_);
    IlluminationTestRecord record;
    record.agreeing_tests = agreeing;
    record.acted = acted;
    guard_.after_observe(AdaptationStep{{}, &record, false}, localizer_, rng_);
    return localizer_.observations_trusted();
  }

  std::mt19937_64 rng_{2};
  test::ScriptedLegs legs_;
  LocalizingRobot localizer_;
  LightDoubtGuard guard_;
};

TEST_F(LightDoubtGuardTest, SetsTheMapAsideFromTheFirstTestOutOfRangeUntilTheAdapterActs) {
  EXPECT_TRUE(trusted_after(0));
  EXPECT_FALSE(trusted_after(1));
  EXPECT_TRUE(trusted_after(2, /*acted=*/true));  // a switch, a learned light or a close-up
  EXPECT_TRUE(trusted_after(0));
}

TEST_F(LightDoubtGuardTest, TrustsAgainWhenATestIsWithinRange) {
  EXPECT_TRUE(trusted_after(0));
  EXPECT_FALSE(trusted_after(1));
  EXPECT_TRUE(trusted_after(0));
}

// Frames without a test change nothing; neither does a doubt with no in-range test before it (the light was
// out of range since the start), nor one after a failed learning (the robot lives with the map it has).
TEST_F(LightDoubtGuardTest, LeavesTheMapTrustedWithoutAnInRangeTestToReturnTo) {
  localizer_.step(nullptr, rng_);
  guard_.after_observe(AdaptationStep{}, localizer_, rng_);
  EXPECT_TRUE(localizer_.observations_trusted());
  EXPECT_TRUE(trusted_after(1));
  EXPECT_TRUE(trusted_after(2, /*acted=*/true));  // learning failed
  EXPECT_TRUE(trusted_after(1));
  EXPECT_TRUE(trusted_after(2, /*acted=*/true));
}

}  // namespace
}  // namespace autocolor::agent
