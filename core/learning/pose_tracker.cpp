#include "core/learning/pose_tracker.hpp"

#include <cmath>

namespace autocolor::learning {

void DeadReckoning::reset(const world::Pose2D& start) {
  pose_ = start;
  sd_ = {};
}

void DeadReckoning::on_odometry(const world::Pose2D& motion) {
  pose_ = world::compose(pose_, motion);
  const double distance = std::hypot(motion.x, motion.y), turn = std::abs(motion.theta);
  sd_.position_mm += options_.position_sd_per_mm * distance + options_.position_sd_per_rad * turn;
  sd_.heading_rad += options_.heading_sd_per_rad * turn + options_.heading_sd_per_mm * distance;
}

}  // namespace autocolor::learning
