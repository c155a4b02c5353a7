#include "core/learning/pose_tracker.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace autocolor::learning {

PoseUncertainty filter_spread(const localization::PoseEstimate& estimate) {
  const Eigen::Matrix3d& covariance = estimate.covariance;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> position(covariance.topLeftCorner<2, 2>(), Eigen::EigenvaluesOnly);
  return {std::sqrt(std::max(0.0, position.eigenvalues().maxCoeff())), std::sqrt(std::max(0.0, covariance(2, 2)))};
}

PoseUncertainty floored_spread(const localization::PoseEstimate& estimate, const PoseUncertainty& floor) {
  const PoseUncertainty spread = filter_spread(estimate);
  return {std::max(floor.position_mm, spread.position_mm), std::max(floor.heading_rad, spread.heading_rad)};
}

void DeadReckoning::start_at(const world::Pose2D& start) {
  robot_.take_odometry();
  pose_ = start;
  earlier_variance_ = walk_sd_ = {};
}

void DeadReckoning::on_walk_started() {
  earlier_variance_.position_mm += walk_sd_.position_mm * walk_sd_.position_mm;
  earlier_variance_.heading_rad += walk_sd_.heading_rad * walk_sd_.heading_rad;
  walk_sd_ = {};
}

std::optional<agent::CameraFrame> DeadReckoning::next_frame(const color::ColorMap*) {
  std::optional<agent::CameraFrame> frame = robot_.next_frame();
  if (!frame) return frame;
  const world::Pose2D motion = robot_.take_odometry();
  pose_ = world::compose(pose_, motion);
  const double distance = std::hypot(motion.x, motion.y), turn = std::abs(motion.theta);
  walk_sd_.position_mm += options_.position_sd_per_mm * distance + options_.position_sd_per_rad * turn +
                          std::sqrt(earlier_variance_.heading_rad) * distance;
  walk_sd_.heading_rad += options_.heading_sd_per_rad * turn + options_.heading_sd_per_mm * distance;
  return frame;
}

PoseUncertainty DeadReckoning::uncertainty() const {
  return {std::sqrt(earlier_variance_.position_mm + walk_sd_.position_mm * walk_sd_.position_mm),
          std::sqrt(earlier_variance_.heading_rad + walk_sd_.heading_rad * walk_sd_.heading_rad)};
}

}  // namespace autocolor::learning
