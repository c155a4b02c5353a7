#include "core/agent/confirmation_look.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace autocolor::agent {

std::string ConfirmationLookOptions::validation_error() const {
  if (pans_rad.empty()) return "pans_rad must hold at least one pan";
  if (max_settle_frames < 1) return "max_settle_frames must be >= 1";
  if (!(settled_head_rad > 0)) return "settled_head_rad must be > 0";
  return {};
}

std::vector<CameraFrame> confirmation_look(Robot& robot, const ConfirmationLookOptions& options,
                                          const std::function<void(const CameraFrame&)>& on_frame) {
  if (const std::string error = options.validation_error(); !error.empty())
    throw std::invalid_argument("ConfirmationLookOptions: " + error);
  robot.stop_walking();
  std::vector<CameraFrame> views;
  views.reserve(options.pans_rad.size());
  for (double pan : options.pans_rad) {
    robot.set_head({pan, options.tilt_rad});
    for (int i = 0; i < options.max_settle_frames; ++i) {
      std::optional<CameraFrame> frame = robot.next_frame();
      if (!frame) return views;
      if (on_frame) on_frame(*frame);
      const bool settled = std::abs(frame->head.pan - pan) < options.settled_head_rad &&
                           std::abs(frame->head.tilt - options.tilt_rad) < options.settled_head_rad;
      if (settled || i + 1 == options.max_settle_frames) {
        frame->image = frame->image.clone();  // a camera may reuse its buffer for the next frame
        views.push_back(std::move(*frame));
        break;
      }
    }
  }
  return views;
}

}  // namespace autocolor::agent
