#pragma once
// The ERS-7's legs and neck: walks executed from the robot's own odometry with errors that grow with distance and
// turn, the gait's shake of the camera, and head pan/tilt driven at a limited rate. The body cannot pass through
// the field's objects or the room's walls: a step that would take it into one only turns, while the legs go on
// measuring the step they tried, as an Aibo's do when it pushes against a goal.

#include <random>
#include <vector>

#include "core/world/camera.hpp"
#include "core/world/obstacles.hpp"
#include "core/world/pose.hpp"

namespace autocolor::sim {

struct GaitOptions {
  double max_forward_mm_s = 250;  // an ERS-7 walks at about 0.2-0.3 m/s
  double max_sideways_mm_s = 150;
  double max_turn_rad_s = 1.2;
  double position_tolerance_mm = 8;
  double angle_tolerance_rad = 0.03;
  // Per walk, drawn when it starts: how much the feet slip (true / measured motion - 1) and heading drift.
  double translation_scale_sd = 0.06;
  double rotation_scale_sd = 0.08;
  double drift_rad_per_m_sd = 0.06;
  // Per frame: random scuffing on top, scaled by the frame's motion.
  double step_noise_share = 0.15;
  // The camera's shake while walking: a gait cycle of sinusoids plus frame-to-frame noise.
  double gait_hz = 2.2;
  double jitter_pitch_rad = 0.035, jitter_roll_rad = 0.025, jitter_yaw_rad = 0.015, jitter_height_mm = 6;
  double jitter_noise_rad = 0.006;
  // The neck.
  double head_rate_rad_s = 3.5;
  // The body against obstacles: a disc about the ERS-7's 180 mm wide, 320 mm long torso with its legs.
  double body_radius_mm = 110;
  double min_pan_rad = -1.6, max_pan_rad = 1.6, min_tilt_rad = -1.3, max_tilt_rad = 0.75;
};

// Holds the true state; the odometry it reports is what the legs measured, not the truth.
class LeggedMotion {
 public:
  // The room's walls stand `room_half_size_mm` from the centre along x and y.
  LeggedMotion(const world::Pose2D& start, const world::HeadAngles& head, const GaitOptions& options = {},
               std::vector<world::Footprint> obstacles = {},
               const Eigen::Vector2d& room_half_size_mm = Eigen::Vector2d::Constant(kNoWalls));

  // Starts walking to `relative_target` (in the robot frame now); draws this walk's errors from `rng`.
  void walk(const world::Pose2D& relative_target, std::mt19937_64& rng);
  void stop() { walking_ = false; }
  bool walking() const { return walking_; }
  // The head turns towards these angles (clamped to the joints' range) at the neck's rate.
  void point_head(const world::HeadAngles& target);

  // Advances the legs, the neck and the shake by `dt_s`.
  void step(double dt_s, std::mt19937_64& rng);

  const world::Pose2D& true_pose() const { return true_pose_; }
  const world::HeadAngles& head() const { return head_; }
  const world::CameraJitter& jitter() const { return jitter_; }
  // Steps so far whose motion an obstacle stopped.
  int blocked_steps() const { return blocked_steps_; }
  // Measured motion since the previous call, in the robot frame at that call.
  world::Pose2D take_odometry();

 private:
  static constexpr double kNoWalls = 1e12;
  // How far the body's centre at `point` is from the nearest obstacle or wall.
  double clearance(const Eigen::Vector2d& point) const;

  GaitOptions options_;
  std::vector<world::Footprint> obstacles_;
  Eigen::Vector2d room_half_size_mm_;
  world::Pose2D true_pose_;
  world::HeadAngles head_, head_target_;
  world::CameraJitter jitter_;
  double gait_phase_ = 0;
  bool walking_ = false;
  world::Pose2D target_;        // the walk's target in the frame where it started (odometry)
  world::Pose2D walked_;        // measured motion since the walk started
  world::Pose2D odometry_;      // measured motion since take_odometry
  double translation_scale_ = 1, rotation_scale_ = 1, drift_rad_per_mm_ = 0;
  int blocked_steps_ = 0;
};

}  // namespace autocolor::sim
