#pragma once
// The robot as the agent sees it: camera frames, odometry, walk and head commands, and the robot's clock.
// The simulated ERS-7, a camera and a recorded folder all implement it (robot/), so the agent runs unchanged.

#include <cstdint>
#include <optional>
#include <string>

#include "core/color/ycbcr.hpp"
#include "core/world/camera.hpp"
#include "core/world/pose.hpp"

namespace autocolor::agent {

struct CameraFrame {
  color::YccImage image;      // Y, Cb, Cr per pixel
  double time_s = 0;          // robot time at exposure
  world::HeadAngles head;     // head angles at exposure, as the joints report them
  std::uint64_t sequence = 0;  // counts frames from 0
};

// A walk, always executed as a motion relative to where the robot is when it starts walking.
struct WalkCommand {
  world::Pose2D relative_target;

  static WalkCommand relative(const world::Pose2D& target) { return {target}; }
  // An absolute field target reached from the pose the agent believes it has.
  static WalkCommand absolute(const world::Pose2D& target, const world::Pose2D& believed_pose) {
    return {world::between(target, believed_pose)};
  }
};

struct RobotDescription {
  std::string kind;  // "simulated", "camera", "recorded"
  world::CameraIntrinsics intrinsics;
  bool can_move = true;                       // false for a fixed camera or a recording
  std::optional<world::Pose2D> known_pose;    // a fixed camera's pose when the user gave it
};

class Robot {
 public:
  virtual ~Robot() = default;

  virtual RobotDescription describe() const = 0;
  // The robot's clock in seconds; it only moves forward.
  virtual double now() const = 0;
  // Waits for (or, in simulation, advances time to) the next camera frame and returns it.
  // Returns nothing when the source has ended (a recording's last frame was read).
  virtual std::optional<CameraFrame> next_frame() = 0;
  // The body motion measured by the legs since the previous call, in the robot frame at that call.
  virtual world::Pose2D take_odometry() = 0;
  virtual void walk(const WalkCommand& command) = 0;
  virtual void stop_walking() = 0;
  virtual bool is_walking() const = 0;
  virtual void set_head(const world::HeadAngles& head) = 0;
};

}  // namespace autocolor::agent
