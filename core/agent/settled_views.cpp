#include "core/agent/settled_views.hpp"

#include <cmath>
#include <stdexcept>

namespace autocolor::agent {

std::string HeadLook::validation_error() const {
  if (pans_rad.empty()) return "pans_rad must hold at least one pan";
  if (max_settle_frames < 1) return "max_settle_frames must be >= 1";
  if (!(settled_head_rad > 0)) return "settled_head_rad must be > 0";
  return {};
}

std::vector<CameraFrame> settled_views(Robot& robot, const HeadLook& look,
                                       const std::function<void(const CameraFrame&)>& on_frame) {
  if (const std::string error = look.validation_error(); !error.empty())
    throw std::invalid_argument("HeadLook: " + error);
  robot.stop_walking();
  std::vector<CameraFrame> views;
  views.reserve(look.pans_rad.size());
  for (double pan : look.pans_rad) {
    robot.set_head({pan, look.tilt_rad});
    for (int i = 0; i < look.max_settle_frames; ++i) {
      std::optional<CameraFrame> frame = robot.next_frame();
      if (!frame) return views;
      if (on_frame) on_frame(*frame);
      const bool settled = std::abs(frame->head.pan - pan) < look.settled_head_rad &&
                           std::abs(frame->head.tilt - look.tilt_rad) < look.settled_head_rad;
      if (settled || i + 1 == look.max_settle_frames) {
        frame->image = frame->image.clone();
        views.push_back(std::move(*frame));
        break;
      }
    }
  }
  return views;
}

}  // namespace autocolor::agent
