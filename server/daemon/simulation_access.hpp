#pragma once
// What the daemon may ask of a simulated robot beyond agent::Robot: the light, the ground truth, and labelled
// frames for the baseline map. A camera or a recording has none of it (the daemon then gets nullptr).

#include <cstdint>
#include <vector>

#include "core/color/training.hpp"
#include "core/world/pose.hpp"
#include "robot/scenario/lighting_schedule.hpp"

namespace autocolor::daemon {

using Lighting = scenario::Lighting;

enum class LightingChange { Step, Ramp };

class SimulationAccess {
 public:
  virtual ~SimulationAccess() = default;

  // Called on the loop thread only, like the robot's own methods.
  virtual Lighting lighting() const = 0;
  // From now (robot time): jump to `target`, or move to it linearly over `duration_s`.
  virtual void change_lighting(const Lighting& target, LightingChange change, double duration_s) = 0;
  // Ground truth of the frame next_frame() returned last.
  virtual world::Pose2D true_pose() const = 0;

  // Frames from random poses on the field under `lighting`, rendered independently of the running robot;
  // safe to call from any thread (a learning job runs it on its own).
  // Labels are color::FieldColor values.
  virtual std::vector<color::LabelledFrame> render_labelled_frames(const Lighting& lighting, int count,
                                                            std::uint64_t seed) const = 0;
};

}  // namespace autocolor::daemon
