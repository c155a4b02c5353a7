#include "core/agent/confirmation_look.hpp"

namespace autocolor::agent {

ConfirmationLookOptions::ConfirmationLookOptions() {
  pans_rad = {-1.5, -0.6, 0.6, 1.5};  // to both sides of straight ahead, out to near the neck's ±1.6 rad
  tilt_rad = -0.25;                   // the session's look-around tilt
}

std::vector<CameraFrame> confirmation_look(Robot& robot, const ConfirmationLookOptions& options,
                                          const std::function<void(const CameraFrame&)>& on_frame) {
  return settled_views(robot, options, on_frame);
}

}  // namespace autocolor::agent
