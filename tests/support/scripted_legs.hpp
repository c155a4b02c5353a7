#pragma once
// A robot for agent tests without a simulator: legs that do exactly (or a share of) what they are told, and a
// camera that shows nothing; and the filter options under which its dead reckoning is followed closely.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <utility>

#include "core/agent/localizing_robot.hpp"
#include "core/agent/robot.hpp"

namespace autocolor::test {

// Legs that walk straight to the commanded relative target at a fixed speed, turning on the way, and report
// their true motion as odometry; `executed_share` < 1 makes them stop early (each walk covers only that share
// of the commanded motion), so only re-planning from the estimate gets the robot there. No camera content: the
// tests localize without a color map (odometry only), so the estimate is dead reckoning from the true motion.
class ScriptedLegs final : public agent::Robot {
 public:
  explicit ScriptedLegs(const world::Pose2D& start, double executed_share = 1.0, bool legs_work = true)
      : pose_(start), executed_share_(executed_share), legs_work_(legs_work) {}

  agent::RobotDescription describe() const override { return {"scripted", {}, true, std::nullopt}; }
  double now() const override { return time_s_; }
  std::optional<agent::CameraFrame> next_frame() override {
    if (frames_ > 0) advance();
    time_s_ = static_cast<double>(frames_) * kFramePeriod;
    return agent::CameraFrame{image_, time_s_, head_, frames_++};
  }
  world::Pose2D take_odometry() override { return std::exchange(odometry_, world::Pose2D{}); }
  void walk(const agent::WalkCommand& command) override {
    ++walks_;
    if (!legs_work_) return;
    target_ = command.relative_target;
    target_.x *= executed_share_, target_.y *= executed_share_, target_.theta *= executed_share_;
    walked_ = {};
    walking_ = true;
  }
  void stop_walking() override { walking_ = false; }
  bool is_walking() const override { return walking_; }
  void set_head(const world::HeadAngles& head) override {
    head_ = head;
    min_pan_ = std::min(min_pan_, head.pan);
    max_pan_ = std::max(max_pan_, head.pan);
  }

  const world::Pose2D& pose() const { return pose_; }
  int walks() const { return walks_; }
  double min_pan() const { return min_pan_; }
  double max_pan() const { return max_pan_; }

 private:
  static constexpr double kFramePeriod = 1.0 / 30, kSpeed = 200 * kFramePeriod, kTurn = 1.0 * kFramePeriod;

  void advance() {
    if (!walking_) return;
    const world::Pose2D remaining = world::between(target_, walked_);
    const double distance = std::hypot(remaining.x, remaining.y);
    const double move_share = distance > kSpeed ? kSpeed / distance : 1.0;
    const double turn_share = std::abs(remaining.theta) > kTurn ? kTurn / std::abs(remaining.theta) : 1.0;
    const world::Pose2D step{remaining.x * move_share, remaining.y * move_share, remaining.theta * turn_share};
    walked_ = world::compose(walked_, step);
    pose_ = world::compose(pose_, step);
    odometry_ = world::compose(odometry_, step);
    const world::Pose2D left = world::between(target_, walked_);
    if (std::hypot(left.x, left.y) < 0.5 && std::abs(left.theta) < 1e-3) walking_ = false;
  }

  world::Pose2D pose_, target_, walked_, odometry_;
  double executed_share_;
  bool legs_work_;
  bool walking_ = false;
  double time_s_ = 0;
  std::uint64_t frames_ = 0;
  int walks_ = 0;
  world::HeadAngles head_;
  double min_pan_ = 0, max_pan_ = 0;
  color::YccImage image_ = color::YccImage(160, 208, cv::Vec3b(0, 128, 128));
};

inline agent::LocalizingRobotOptions quiet_filter() {
  agent::LocalizingRobotOptions options;
  options.start_sd = {1, 1, 0.001};
  options.filter.motion.translation_floor_mm = 0.5;  // particles follow the odometry closely
  options.filter.motion.rotation_floor_rad = 0.0005;
  return options;
}

}  // namespace autocolor::test
