#pragma once
// The loop thread's small helpers: pacing to robot time, the frame rate, the wander walk, timing the capture,
// and copying a frame's detections and particles into a snapshot.

#include <atomic>
#include <chrono>
#include <deque>
#include <vector>

#include "core/agent/robot.hpp"
#include "core/color/ycbcr.hpp"
#include "core/localization/particle_filter.hpp"
#include "core/vision/objects.hpp"
#include "core/world/field.hpp"
#include "server/daemon/snapshot.hpp"

namespace autocolor::daemon {

using Clock = std::chrono::steady_clock;

inline double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}
inline double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// Holds the loop to robot time / speed in wall time. After a stall (a slow frame, a debugger) it starts
// counting afresh instead of racing to catch up.
class Pacer {
 public:
  explicit Pacer(double speed) : speed_(speed) {}
  void wait_for(double robot_time_s, const std::atomic<bool>& stop);

 private:
  double speed_;
  bool started_ = false;
  Clock::time_point start_wall_;
  double start_robot_ = 0;
};

// Frames per wall second over the last second.
class RateMeter {
 public:
  double tick(Clock::time_point now);

 private:
  std::deque<Clock::time_point> times_;
};

// Keeps a mobile robot looking around when it is not learning: a 0.5 m square walk and a head sweep, so the
// camera sees every side of the field. The open-loop square drifts; a forward leg whose view (the bottom rows
// of the segmented frame, the floor about half a metre away) is mostly not carpet turns back instead, so the
// robot stays on the field and out of the goals. Off the carpet, or inside a goal, the camera sees the room's
// floor and walls or one goal face, views no session frame shows: their (r, g) histograms lie as far from a
// learned illumination's as another lamp's (docs/daemon.md, "Relearning under a constant light").
class Wander {
 public:
  // `labels`: the frame segmented with the map in use, or null without one (then the walk is not steered).
  void step(agent::Robot& robot, double robot_time_s, const color::LabelImage* labels);

 private:
  int leg_ = 0;
  bool forward_ = false;  // the leg in progress walks forward
};

// Whether at most `share` of the bottom `rows` rows of `labels` (the middle third of the columns) are carpet
// green (not white: a grey floor may pass for white, and the lines are thin).
bool little_carpet_ahead(const color::LabelImage& labels, int rows, double share);

// The loop's robot seen through a stopwatch on next_frame(), so that the capture's share of a localizing step
// is known.
class CaptureTimedRobot final : public agent::Robot {
 public:
  explicit CaptureTimedRobot(agent::Robot& robot) : robot_(robot) {}

  agent::RobotDescription describe() const override { return robot_.describe(); }
  double now() const override { return robot_.now(); }
  std::optional<agent::CameraFrame> next_frame() override;
  world::Pose2D take_odometry() override { return robot_.take_odometry(); }
  void walk(const agent::WalkCommand& command) override { robot_.walk(command); }
  void stop_walking() override { robot_.stop_walking(); }
  bool is_walking() const override { return robot_.is_walking(); }
  void set_head(const world::HeadAngles& head) override { robot_.set_head(head); }

  double last_capture_s() const { return last_capture_s_; }

 private:
  agent::Robot& robot_;
  double last_capture_s_ = 0;
};

void copy_detections(const vision::FrameObjects& objects, const world::FieldStructure& field,
                     std::vector<Detection>& out);
// An even subsample of at most `limit` particles, so the stream's message size does not grow with the filter.
void copy_particles(const localization::ParticleFilter& filter, std::size_t limit, std::vector<Particle>& out);

}  // namespace autocolor::daemon
