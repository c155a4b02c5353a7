// The daemon's wander keeps the robot on the carpet: a forward leg that looks at no carpet turns back.
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "server/daemon/loop_support.hpp"

namespace autocolor::daemon {
namespace {

constexpr auto kGreen = color::label_of(color::FieldColor::Green);

// Records the legs it is told to walk; a leg lasts until stop_walking() or finish_leg().
class LegRecorder final : public agent::Robot {
 public:
  agent::RobotDescription describe() const override { return {}; }
  double now() const override { return 0; }
  std::optional<agent::CameraFrame> next_frame() override { return std::nullopt; }
  world::Pose2D take_odometry() override { return {}; }
  void walk(const agent::WalkCommand& command) override {
    legs.push_back(command.relative_target);
    walking = true;
  }
  void stop_walking() override {
    walking = false;
    ++stops;
  }
  bool is_walking() const override { return walking; }
  void set_head(const world::HeadAngles&) override {}
  void finish_leg() { walking = false; }

  std::vector<world::Pose2D> legs;
  bool walking = false;
  int stops = 0;
};

color::LabelImage carpet_up_to_row(int rows_of_carpet) {
  color::LabelImage labels(160, 208, color::kUnknownLabel);
  labels.rowRange(160 - rows_of_carpet, 160).setTo(kGreen);
  return labels;
}

TEST(LittleCarpetAhead, LooksAtTheMiddleThirdOfTheBottomRows) {
  EXPECT_TRUE(little_carpet_ahead(carpet_up_to_row(0), 10, 0.2));
  EXPECT_FALSE(little_carpet_ahead(carpet_up_to_row(10), 10, 0.2));
  EXPECT_TRUE(little_carpet_ahead(carpet_up_to_row(2), 10, 0.2));    // 20% of the rows: at most the share
  EXPECT_FALSE(little_carpet_ahead(carpet_up_to_row(3), 10, 0.2));   // 30%
  color::LabelImage sides = carpet_up_to_row(0);
  sides.colRange(0, 69).setTo(kGreen);  // carpet only left of the middle third
  EXPECT_TRUE(little_carpet_ahead(sides, 10, 0.2));
  color::LabelImage white = carpet_up_to_row(0);
  white.rowRange(150, 160).setTo(color::label_of(color::FieldColor::White));  // a grey floor passing for white
  EXPECT_TRUE(little_carpet_ahead(white, 10, 0.2));
}

TEST(Wander, AForwardLegThatLeavesTheCarpetTurnsBack) {
  LegRecorder robot;
  const color::LabelImage on_carpet = carpet_up_to_row(160), off_carpet = carpet_up_to_row(0);
  Wander wander;
  wander.step(robot, 0, &on_carpet);
  ASSERT_EQ(robot.legs.size(), 1u);
  EXPECT_DOUBLE_EQ(robot.legs[0].x, 500);  // forward
  wander.step(robot, 0.1, &on_carpet);
  EXPECT_EQ(robot.legs.size(), 1u);        // still walking it
  wander.step(robot, 0.2, &off_carpet);
  EXPECT_EQ(robot.stops, 1);
  ASSERT_EQ(robot.legs.size(), 2u);
  EXPECT_DOUBLE_EQ(robot.legs[1].x, 0);
  EXPECT_DOUBLE_EQ(robot.legs[1].theta, std::numbers::pi);  // turned back
  wander.step(robot, 0.3, &off_carpet);    // turning: the view ahead does not stop a turn
  EXPECT_EQ(robot.stops, 1);
  robot.finish_leg();
  wander.step(robot, 0.4, &on_carpet);
  ASSERT_EQ(robot.legs.size(), 3u);
  EXPECT_DOUBLE_EQ(robot.legs[2].x, 500);  // forward again, away from the edge
}

TEST(Wander, WithoutAMapTheSquareIsNotSteered) {
  LegRecorder robot;
  Wander wander;
  for (int leg = 0; leg < 4; ++leg) {
    wander.step(robot, leg, nullptr);
    wander.step(robot, leg + 0.5, nullptr);
    robot.finish_leg();
  }
  ASSERT_EQ(robot.legs.size(), 4u);
  EXPECT_EQ(robot.stops, 0);
  EXPECT_DOUBLE_EQ(robot.legs[1].theta, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(robot.legs[2].x, 500);
}

}  // namespace
}  // namespace autocolor::daemon
