#pragma once
// Where the robot believes it is while it learns: fed the legs' odometry and the frames, asked for the pose and
// how sure it is. Dead reckoning from the known start pose until localization with the partial map works;
// a particle filter behind the same interface once it does.

#include "core/agent/robot.hpp"
#include "core/color/color_map.hpp"
#include "core/learning/sample_extraction.hpp"
#include "core/world/pose.hpp"

namespace autocolor::learning {

class PoseTracker {
 public:
  virtual ~PoseTracker() = default;
  // The robot stands exactly at `start` (the paper's known starting pose).
  virtual void reset(const world::Pose2D& start) = 0;
  // The body motion the legs measured since the last call, in the robot frame then.
  virtual void on_odometry(const world::Pose2D& motion) = 0;
  // A frame and the colors known so far (nullptr: none), to correct the pose where it can.
  virtual void on_frame(const agent::CameraFrame& frame, const color::ColorMap* known) = 0;
  virtual world::Pose2D pose() const = 0;
  virtual PoseUncertainty uncertainty() const = 0;
};

// How fast odometry's error grows (one sigma): for legs that slip, a share of the distance walked and turned.
// The defaults are an ERS-7 walk's (slip of 6% of the distance, 8% of the turn, drift of 3.4° a metre).
struct DeadReckoningOptions {
  double position_sd_per_mm = 0.06;
  double position_sd_per_rad = 10;
  double heading_sd_per_rad = 0.08;
  double heading_sd_per_mm = 0.00006;
};

// Integrates odometry; ignores frames. The sd grows linearly with the distance walked and turned: a walk's slip
// is systematic (legs slip by a scale drawn per walk), so its per-frame pieces add as sds, not as variances.
class DeadReckoning final : public PoseTracker {
 public:
  explicit DeadReckoning(const DeadReckoningOptions& options = {}) : options_(options) {}

  void reset(const world::Pose2D& start) override;
  void on_odometry(const world::Pose2D& motion) override;
  void on_frame(const agent::CameraFrame&, const color::ColorMap*) override {}
  world::Pose2D pose() const override { return pose_; }
  PoseUncertainty uncertainty() const override { return sd_; }

 private:
  DeadReckoningOptions options_;
  world::Pose2D pose_;
  PoseUncertainty sd_;
};

}  // namespace autocolor::learning
