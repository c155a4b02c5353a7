#pragma once
// The learning session's pose from the localizing robot (core/agent): odometry moves its particle filter, the
// landmarks recognised with the colors learned so far correct it, and the filter's spread is the uncertainty.

#include <random>

#include "core/agent/localizing_robot.hpp"
#include "core/learning/pose_tracker.hpp"

namespace autocolor::learning {

// Refers to `robot` and `rng`, which must outlive it.
class LocalizingTracker final : public PoseTracker {
 public:
  LocalizingTracker(agent::LocalizingRobot& robot, std::mt19937_64& rng) : robot_(robot), rng_(rng) {}

  void start_at(const world::Pose2D& start) override { robot_.start_at(start, rng_); }
  std::optional<agent::CameraFrame> next_frame(const color::ColorMap* known) override;
  world::Pose2D pose() const override { return robot_.believed_pose(); }
  PoseUncertainty uncertainty() const override { return filter_spread(robot_.estimate()); }

 private:
  agent::LocalizingRobot& robot_;
  std::mt19937_64& rng_;
};

}  // namespace autocolor::learning
