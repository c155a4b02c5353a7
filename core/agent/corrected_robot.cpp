#include "core/agent/corrected_robot.hpp"

namespace autocolor::agent {

std::optional<CameraFrame> VignettingCorrectedRobot::next_frame() {
  std::optional<CameraFrame> frame = robot_.next_frame();
  if (!frame || !correction_) return frame;
  correction_->apply(frame->image, corrected_);
  frame->image = corrected_;
  return frame;
}

}  // namespace autocolor::agent
