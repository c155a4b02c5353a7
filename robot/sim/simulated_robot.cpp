#include "robot/sim/simulated_robot.hpp"

#include <stdexcept>

namespace autocolor::sim {
namespace {
const world::Pose2D& start_pose(const scenario::Scenario& scenario, std::size_t index) {
  if (index >= scenario.start_poses.size())
    throw std::invalid_argument("start pose " + std::to_string(index) + " does not exist: scenario \"" + scenario.name +
                                "\" has " + std::to_string(scenario.start_poses.size()));
  return scenario.start_poses[index];
}
}  // namespace

SimulatedRobot::SimulatedRobot(scenario::Scenario scenario, const SimulatedRobotOptions& options)
    : scenario_(std::move(scenario)),
      frame_period_s_(options.frame_rate_hz > 0 ? 1.0 / options.frame_rate_hz
                                                : throw std::invalid_argument("frame rate must be > 0")),
      simulator_(scenario_, options.sensor),
      motion_(start_pose(scenario_, options.start_pose_index), options.initial_head, options.gait,
              world::obstacle_footprints(scenario_.field),
              0.5 * Eigen::Vector2d(scenario_.room.length_mm, scenario_.room.width_mm)),
      lighting_(scenario_.lighting),
      motion_rng_(options.seed.value_or(scenario_.seed)),
      noise_rng_(options.seed.value_or(scenario_.seed) + 1) {}

agent::RobotDescription SimulatedRobot::describe() const {
  return {"simulated", simulator_.intrinsics(), true, std::nullopt};
}

std::optional<agent::CameraFrame> SimulatedRobot::next_frame() {
  if (frames_ > 0) {
    motion_.step(frame_period_s_, motion_rng_);
    time_s_ = static_cast<double>(frames_) * frame_period_s_;
  }
  truth_.body = motion_.true_pose();
  truth_.head = motion_.head();
  truth_.jitter = motion_.jitter();
  truth_.camera = world::camera_pose(truth_.body, truth_.head, truth_.jitter);
  truth_.lighting = lighting_.at(time_s_);
  simulator_.render(truth_.camera, truth_.lighting, noise_rng_, frame_);
  frame_.labels.copyTo(truth_.labels);
  frame_.object_ids.copyTo(truth_.object_ids);
  agent::CameraFrame frame{frame_.image.clone(), time_s_, truth_.head, frames_};
  ++frames_;
  return frame;
}

}  // namespace autocolor::sim
