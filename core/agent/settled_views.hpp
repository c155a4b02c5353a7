#pragma once
// Standing looks: the walk stopped, the head turned to each pan in turn at one tilt, one frame taken at each once
// the joints report the head there. The look before learning a light and the camera's calibration use it.

#include <functional>
#include <string>
#include <vector>

#include "core/agent/robot.hpp"

namespace autocolor::agent {

struct HeadLook {
  std::vector<double> pans_rad;
  double tilt_rad = 0;
  int max_settle_frames = 30;  // the head reaches a pan within this many frames, or looks anyway
  double settled_head_rad = 0.02;

  std::string validation_error() const;  // empty when valid
};

// Returns the first frame at each pan with the head settled, its image owned (a camera may reuse its buffer).
// `on_frame`, when set, sees every frame taken (the daemon streams and paces them). Throws std::invalid_argument
// for an invalid look; returns fewer views when the camera ends.
std::vector<CameraFrame> settled_views(Robot& robot, const HeadLook& look,
                                       const std::function<void(const CameraFrame&)>& on_frame = {});

}  // namespace autocolor::agent
