#pragma once
// Before the robot learns a light it does not know, it looks again: standing still, the head at a learning
// session's look-around tilt and at pans beside what is straight ahead, so that views like the session's
// statistic frames are tested too. A beacon or a goal filling the view from 0.5–0.8 m leaves a learned light's
// range as far as a lamp change does; the views beside it stay within range under the same lamp, and not
// under another one (docs/daemon.md, "Relearning under a constant light").

#include <functional>
#include <string>
#include <vector>

#include "core/agent/robot.hpp"

namespace autocolor::agent {

struct ConfirmationLookOptions {
  // To both sides of what is straight ahead, out to near the neck's limit (the ERS-7's ±1.6 rad).
  std::vector<double> pans_rad = {-1.5, -0.6, 0.6, 1.5};
  double tilt_rad = -0.25;                     // the session's look-around tilt
  int max_settle_frames = 30;                  // the head reaches a pan within this many frames, or looks anyway
  double settled_head_rad = 0.02;

  std::string validation_error() const;  // empty when valid
};

// Stops the walk, turns the head to each pan in turn and returns the first frame there with the head settled
// (one per pan). `on_frame`, when set, sees every frame taken (the daemon streams and paces them).
// Throws std::invalid_argument for invalid options; returns fewer views when the camera ends.
std::vector<CameraFrame> confirmation_look(Robot& robot, const ConfirmationLookOptions& options,
                                          const std::function<void(const CameraFrame&)>& on_frame = {});

}  // namespace autocolor::agent
