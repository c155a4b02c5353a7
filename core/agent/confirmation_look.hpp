#pragma once
// Before the robot learns a light it does not know, it looks again: standing still, the head at a learning
// session's look-around tilt and at pans beside what is straight ahead, so that views like the session's
// statistic frames are tested too. A beacon or a goal filling the view from 0.5–0.8 m leaves a learned light's
// range as far as a lamp change does; the views beside it stay within range under the same lamp, and not
// under another one (docs/daemon.md, "Relearning under a constant light").

#include <functional>
#include <vector>

#include "core/agent/settled_views.hpp"

namespace autocolor::agent {

struct ConfirmationLookOptions : HeadLook {
  ConfirmationLookOptions();  // four pans to both sides, at the session's look-around tilt
};

// The settled views of the look (settled_views()).
std::vector<CameraFrame> confirmation_look(Robot& robot, const ConfirmationLookOptions& options,
                                          const std::function<void(const CameraFrame&)>& on_frame = {});

}  // namespace autocolor::agent
