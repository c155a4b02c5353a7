// The look before learning, on a robot whose head moves at most 0.3 rad per frame.
#include "core/agent/confirmation_look.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace autocolor::agent {
namespace {

class SlowHeadRobot final : public Robot {
 public:
  RobotDescription describe() const override { return {}; }
  double now() const override { return static_cast<double>(frames) / 30.0; }
  std::optional<CameraFrame> next_frame() override {
    const auto toward = [](double from, double to) { return from + std::clamp(to - from, -0.3, 0.3); };
    head = {toward(head.pan, target.pan), toward(head.tilt, target.tilt)};
    ++frames;
    return CameraFrame{color::YccImage(2, 2, cv::Vec3b(0, 0, 0)), now(), head, frames - 1};
  }
  world::Pose2D take_odometry() override { return {}; }
  void walk(const WalkCommand&) override { walking = true; }
  void stop_walking() override { walking = false; }
  bool is_walking() const override { return walking; }
  void set_head(const world::HeadAngles& angles) override { target = angles; }

  world::HeadAngles head{0.6, -0.15}, target{0.6, -0.15};
  std::uint64_t frames = 0;
  bool walking = true;
};

ConfirmationLookOptions two_pans() {
  ConfirmationLookOptions options;
  options.pans_rad = {-0.9, 0.9};
  return options;
}

// From pan 0.6: -0.9 is 1.5 rad away (5 frames), then +0.9 is 1.8 rad away (6 frames).
TEST(ConfirmationLook, TakesOneSettledViewPerPanStandingStill) {
  SlowHeadRobot robot;
  int seen = 0;
  const std::vector<CameraFrame> views = confirmation_look(robot, two_pans(), [&](const CameraFrame&) { ++seen; });
  EXPECT_FALSE(robot.walking);
  ASSERT_EQ(views.size(), 2u);
  EXPECT_EQ(views[0].sequence, 4u);
  EXPECT_NEAR(views[0].head.pan, -0.9, 1e-9);
  EXPECT_NEAR(views[0].head.tilt, -0.25, 1e-9);
  EXPECT_EQ(views[1].sequence, 10u);
  EXPECT_NEAR(views[1].head.pan, 0.9, 1e-9);
  EXPECT_EQ(seen, 11);
}

// A head that cannot settle within max_settle_frames is looked with anyway.
TEST(ConfirmationLook, LooksAnywayAfterTheSettleFrames) {
  SlowHeadRobot robot;
  ConfirmationLookOptions options = two_pans();
  options.max_settle_frames = 2;
  const std::vector<CameraFrame> views = confirmation_look(robot, options);
  ASSERT_EQ(views.size(), 2u);
  EXPECT_EQ(views[0].sequence, 1u);
  EXPECT_NEAR(views[0].head.pan, 0.0, 1e-9);
  EXPECT_EQ(views[1].sequence, 3u);
}

TEST(ConfirmationLook, RejectsBadOptions) {
  SlowHeadRobot robot;
  ConfirmationLookOptions options;
  options.pans_rad.clear();
  EXPECT_THROW(confirmation_look(robot, options), std::invalid_argument);
}

}  // namespace
}  // namespace autocolor::agent
