#pragma once
// The simulated ERS-7 on the scenario's field, behind the same interface as a real robot: 30 frames a second of
// simulated time, legged motion with odometry error, the scenario's lighting schedule, and ground truth per frame.

#include <cstdint>
#include <optional>
#include <random>
#include <utility>

#include "core/agent/robot.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/frame_simulator.hpp"
#include "robot/sim/legged_motion.hpp"

namespace autocolor::sim {

struct SimulatedRobotOptions {
  std::size_t start_pose_index = 0;     // into the scenario's start poses
  std::optional<std::uint64_t> seed;    // replaces the scenario's seed
  double frame_rate_hz = 30;
  world::HeadAngles initial_head{0.0, -0.3};
  GaitOptions gait;
  SensorOptions sensor;
};

// What really happened at the last frame.
struct FrameTruth {
  world::Pose2D body;
  world::HeadAngles head;
  world::CameraJitter jitter;
  world::CameraPose camera;
  scenario::Lighting lighting;
  color::LabelImage labels;
  cv::Mat1b object_ids;
};

// Randomness: the motion and the sensor noise each have their own std::mt19937_64, seeded from the seed
// (seed and seed + 1), so the same scenario, seed and commands give the same frames byte for byte.
// Not final: the daemon's simulated source adds lighting control and ground-truth access on top.
class SimulatedRobot : public agent::Robot {
 public:
  // Throws std::invalid_argument when the start pose index is out of range or the frame rate is not positive.
  explicit SimulatedRobot(scenario::Scenario scenario, const SimulatedRobotOptions& options = {});

  agent::RobotDescription describe() const override;
  double now() const override { return time_s_; }
  std::optional<agent::CameraFrame> next_frame() override;
  world::Pose2D take_odometry() override { return motion_.take_odometry(); }
  void walk(const agent::WalkCommand& command) override { motion_.walk(command.relative_target, motion_rng_); }
  void stop_walking() override { motion_.stop(); }
  bool is_walking() const override { return motion_.walking(); }
  void set_head(const world::HeadAngles& head) override { motion_.point_head(head); }

  const FrameTruth& truth() const { return truth_; }
  const scenario::Scenario& scenario() const { return scenario_; }
  world::Pose2D true_pose() const { return motion_.true_pose(); }
  // Steps an obstacle stopped the body in (it walked into one of the field's objects).
  int blocked_steps() const { return motion_.blocked_steps(); }

  // The light over time (robot time); the scenario's schedule until replaced.
  const scenario::LightingSchedule& lighting_schedule() const { return lighting_; }
  void set_lighting_schedule(scenario::LightingSchedule schedule) { lighting_ = std::move(schedule); }

 private:
  scenario::Scenario scenario_;
  double frame_period_s_;
  FrameSimulator simulator_;
  LeggedMotion motion_;
  scenario::LightingSchedule lighting_;
  std::mt19937_64 motion_rng_, noise_rng_;
  double time_s_ = 0;
  std::uint64_t frames_ = 0;
  SimulatedFrame frame_;
  FrameTruth truth_;
};

}  // namespace autocolor::sim
