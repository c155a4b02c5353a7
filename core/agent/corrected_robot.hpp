#pragma once
// A robot whose frames come through the camera's vignetting correction. It sits between the robot and all that
// looks at frames (the learning session and its tracker, the localizing robot, the daemon's loop), so a color
// map is learned and used on one camera whose corners look like its centre.

#include <optional>

#include "core/agent/robot.hpp"
#include "core/color/vignetting.hpp"

namespace autocolor::agent {

// Refers to `robot`, which must outlive it. A frame's image is the corrected robot's buffer, valid until the
// next frame (as a camera's). Not thread-safe.
class VignettingCorrectedRobot final : public Robot {
 public:
  explicit VignettingCorrectedRobot(Robot& robot) : robot_(robot) {}

  // From the next frame on; nothing: frames pass unchanged (the camera is not calibrated yet).
  void set_correction(std::optional<color::VignettingCorrection> correction) { correction_ = std::move(correction); }
  const std::optional<color::VignettingCorrection>& correction() const { return correction_; }

  RobotDescription describe() const override { return robot_.describe(); }
  double now() const override { return robot_.now(); }
  std::optional<CameraFrame> next_frame() override;
  world::Pose2D take_odometry() override { return robot_.take_odometry(); }
  void walk(const WalkCommand& command) override { robot_.walk(command); }
  void stop_walking() override { robot_.stop_walking(); }
  bool is_walking() const override { return robot_.is_walking(); }
  void set_head(const world::HeadAngles& head) override { robot_.set_head(head); }

 private:
  Robot& robot_;
  std::optional<color::VignettingCorrection> correction_;
  color::YccImage corrected_;
};

}  // namespace autocolor::agent
