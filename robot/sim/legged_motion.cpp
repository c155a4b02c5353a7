#include "robot/sim/legged_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace autocolor::sim {

LeggedMotion::LeggedMotion(const world::Pose2D& start, const world::HeadAngles& head, const GaitOptions& options,
                           std::vector<world::Footprint> obstacles, const Eigen::Vector2d& room_half_size_mm)
    : options_(options), obstacles_(std::move(obstacles)), room_half_size_mm_(room_half_size_mm), true_pose_(start) {
  point_head(head);
  head_ = head_target_;
}

void LeggedMotion::walk(const world::Pose2D& relative_target, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  translation_scale_ = 1 + options_.translation_scale_sd * normal(rng);
  rotation_scale_ = 1 + options_.rotation_scale_sd * normal(rng);
  drift_rad_per_mm_ = options_.drift_rad_per_m_sd * normal(rng) / 1000.0;
  target_ = relative_target;
  walked_ = {};
  walking_ = true;
}

void LeggedMotion::point_head(const world::HeadAngles& target) {
  head_target_ = {std::clamp(target.pan, options_.min_pan_rad, options_.max_pan_rad),
                  std::clamp(target.tilt, options_.min_tilt_rad, options_.max_tilt_rad)};
}

void LeggedMotion::step(double dt_s, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const double max_head_step = options_.head_rate_rad_s * dt_s;
  head_.pan += std::clamp(head_target_.pan - head_.pan, -max_head_step, max_head_step);
  head_.tilt += std::clamp(head_target_.tilt - head_.tilt, -max_head_step, max_head_step);

  if (walking_) {
    const world::Pose2D remaining = world::between(target_, walked_);
    if (std::hypot(remaining.x, remaining.y) <= options_.position_tolerance_mm &&
        std::abs(remaining.theta) <= options_.angle_tolerance_rad) {
      walking_ = false;
    } else {
      // A step along the straight line to the target, turning on the way, within the gait's speed limits.
      const double reach = std::hypot(remaining.x / (options_.max_forward_mm_s * dt_s),
                                      remaining.y / (options_.max_sideways_mm_s * dt_s));
      const double turn_reach = std::abs(remaining.theta) / (options_.max_turn_rad_s * dt_s);
      const double share = std::min(1.0, 1.0 / std::max({reach, turn_reach, 1e-12}));
      const world::Pose2D measured{remaining.x * share, remaining.y * share, remaining.theta * share};
      walked_ = world::compose(walked_, measured);
      odometry_ = world::compose(odometry_, measured);
      // The truth: the feet slip by this walk's scale, the heading drifts with distance, and each step scuffs.
      const double distance = std::hypot(measured.x, measured.y);
      const double noise = options_.step_noise_share;
      const world::Pose2D actual{measured.x * translation_scale_ + noise * distance * normal(rng),
                                 measured.y * translation_scale_ + noise * distance * normal(rng),
                                 measured.theta * rotation_scale_ + drift_rad_per_mm_ * distance +
                                     noise * std::abs(measured.theta) * normal(rng)};
      const world::Pose2D stepped = world::compose(true_pose_, actual);
      // Into an obstacle or a wall (nearer than the body allows, and nearer than before): the body only turns.
      const double room = clearance(stepped.position());
      if (room < options_.body_radius_mm && room < clearance(true_pose_.position())) {
        true_pose_.theta = stepped.theta;
        ++blocked_steps_;
      } else {
        true_pose_ = stepped;
      }
    }
  }

  if (walking_) {
    gait_phase_ = std::fmod(gait_phase_ + 2 * std::numbers::pi * options_.gait_hz * dt_s, 2 * std::numbers::pi);
    const double jn = options_.jitter_noise_rad;
    jitter_ = {options_.jitter_pitch_rad * std::sin(2 * gait_phase_) + jn * normal(rng),
               options_.jitter_roll_rad * std::sin(gait_phase_) + jn * normal(rng),
               options_.jitter_yaw_rad * std::sin(gait_phase_ + 0.5) + jn * normal(rng),
               options_.jitter_height_mm * std::cos(2 * gait_phase_)};
  } else {
    jitter_ = {};
  }
}

double LeggedMotion::clearance(const Eigen::Vector2d& point) const {
  const Eigen::Vector2d to_walls = room_half_size_mm_ - point.cwiseAbs();
  return std::min({world::distance_to_nearest(obstacles_, point), to_walls.x(), to_walls.y()});
}

world::Pose2D LeggedMotion::take_odometry() {
  const world::Pose2D measured = odometry_;
  odometry_ = {};
  return measured;
}

}  // namespace autocolor::sim
