#include "robot/sim/simulated_robot.hpp"

#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace autocolor::sim {
namespace {

scenario::Scenario default_scenario() {
  return scenario::load_scenario(std::string(AUTOCOLOR_SCENARIO_DIR) + "/default.json");
}

// A short scripted run: look around, walk, read frames and odometry.
std::vector<agent::CameraFrame> run(SimulatedRobot& robot) {
  std::vector<agent::CameraFrame> frames;
  robot.set_head({0.8, -0.2});
  robot.walk(agent::WalkCommand::relative({600, 200, 0.5}));
  for (int i = 0; i < 45; ++i) frames.push_back(*robot.next_frame());
  return frames;
}

TEST(SimulatedRobot, SameScenarioAndSeedGiveTheSameFramesByteForByte) {
  SimulatedRobot a(default_scenario()), b(default_scenario());
  SimulatedRobotOptions other_seed;
  other_seed.seed = 12345;
  SimulatedRobot c(default_scenario(), other_seed);
  const auto frames_a = run(a), frames_b = run(b), frames_c = run(c);
  for (std::size_t i = 0; i < frames_a.size(); ++i) {
    ASSERT_EQ(cv::norm(frames_a[i].image, frames_b[i].image, cv::NORM_INF), 0) << "frame " << i;
  }
  EXPECT_GT(cv::norm(frames_a.back().image, frames_c.back().image, cv::NORM_L1), 0);
  EXPECT_EQ(a.true_pose().x, b.true_pose().x);
  EXPECT_NE(a.true_pose().x, c.true_pose().x);
}

TEST(SimulatedRobot, ThirtyFramesASecondWithGroundTruthAndTheScheduledLight) {
  scenario::Scenario scenario = default_scenario();
  scenario.lighting = scenario::LightingSchedule({{0, {1000, 3500}, scenario::Transition::Step},
                                                  {1, {400, 2300}, scenario::Transition::Step}});
  SimulatedRobot robot(scenario);
  EXPECT_EQ(robot.describe().kind, "simulated");
  EXPECT_TRUE(robot.describe().can_move);
  const auto frames = run(robot);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_NEAR(frames[i].time_s, static_cast<double>(i) / 30, 1e-9);
    EXPECT_EQ(frames[i].sequence, i);
  }
  EXPECT_DOUBLE_EQ(robot.now(), 44.0 / 30);
  EXPECT_DOUBLE_EQ(robot.truth().lighting.lux, 400);
  EXPECT_EQ(robot.truth().labels.size(), frames.back().image.size());
  EXPECT_GT(cv::countNonZero(robot.truth().object_ids == kCarpetId), 100);
  // The truth's camera pose is the one its body pose, head and shake give.
  const world::CameraPose expected = world::camera_pose(robot.truth().body, robot.truth().head, robot.truth().jitter);
  EXPECT_LT((expected.position - robot.truth().camera.position).norm(), 1e-9);
  // Odometry is what the legs measured: close to, but not exactly, the true motion.
  const world::Pose2D odometry = robot.take_odometry();
  const world::Pose2D start = scenario.start_poses[0];
  const world::Pose2D truth = world::between(robot.true_pose(), start);
  EXPECT_GT(std::hypot(odometry.x, odometry.y), 300);
  EXPECT_LT(std::hypot(odometry.x - truth.x, odometry.y - truth.y), 150);
  SimulatedRobotOptions missing_start;
  missing_start.start_pose_index = 99;
  EXPECT_THROW(SimulatedRobot(scenario, missing_start), std::invalid_argument);
}

}  // namespace
}  // namespace autocolor::sim
