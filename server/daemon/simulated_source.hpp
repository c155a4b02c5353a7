#pragma once
// The simulated ERS-7 as the daemon drives it: the robot interface plus lighting control and ground truth.
// Built from robot/sim's parts (FrameSimulator, LeggedMotion) like sim::SimulatedRobot, because the daemon
// changes the light while running, which SimulatedRobot's fixed scenario schedule does not allow.

#include <random>

#include "core/agent/robot.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/frame_simulator.hpp"
#include "robot/sim/legged_motion.hpp"
#include "server/daemon/simulation_access.hpp"

namespace autocolor::daemon {

class SimulatedSource final : public agent::Robot, public SimulationAccess {
 public:
  // Starts at the scenario's first start pose under its lighting schedule; noise and motion seeded from `seed`.
  SimulatedSource(scenario::Scenario scenario, std::uint64_t seed, double frame_rate_hz = 30);

  agent::RobotDescription describe() const override;
  double now() const override { return time_s_; }
  std::optional<agent::CameraFrame> next_frame() override;
  world::Pose2D take_odometry() override { return motion_.take_odometry(); }
  void walk(const agent::WalkCommand& command) override { motion_.walk(command.relative_target, motion_rng_); }
  void stop_walking() override { motion_.stop(); }
  bool is_walking() const override { return motion_.walking(); }
  void set_head(const world::HeadAngles& head) override { motion_.point_head(head); }

  Lighting lighting() const override { return schedule_.at(time_s_); }
  void change_lighting(const Lighting& target, LightingChange change, double duration_s) override;
  world::Pose2D true_pose() const override { return motion_.true_pose(); }
  std::vector<color::LabelledFrame> render_labelled_frames(const Lighting& lighting, int count,
                                                           std::uint64_t seed) const override;

 private:
  scenario::Scenario scenario_;
  double frame_period_s_;
  sim::FrameSimulator simulator_;
  sim::LeggedMotion motion_;
  scenario::LightingSchedule schedule_;
  std::mt19937_64 motion_rng_, noise_rng_;
  double time_s_ = 0;
  std::uint64_t frames_ = 0;
  sim::SimulatedFrame frame_;
};

}  // namespace autocolor::daemon
