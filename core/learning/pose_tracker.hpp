#pragma once
// Where the robot believes it is while it learns: it takes each frame from the robot with the legs' odometry and
// updates the pose; asked for the pose and how sure it is. Dead reckoning from the known start pose, or the
// localizing robot (particle filter over the landmarks of the colors known so far) behind the same interface.

#include "core/agent/robot.hpp"
#include "core/color/color_map.hpp"
#include "core/learning/sample_extraction.hpp"
#include "core/localization/particle_filter.hpp"
#include "core/world/pose.hpp"

#include <optional>

namespace autocolor::learning {

class PoseTracker {
 public:
  virtual ~PoseTracker() = default;
  // The robot stands at `start` (the paper's known starting pose); motion before now is dropped.
  virtual void start_at(const world::Pose2D& start) = 0;
  // Takes the robot's next frame, moves the pose by the odometry since the last one and corrects it by the
  // frame where the colors known so far (nullptr: none) allow. Nothing when the robot's source has ended.
  virtual std::optional<agent::CameraFrame> next_frame(const color::ColorMap* known) = 0;
  // A new walk was commanded (its slip is drawn anew: errors of different walks are independent).
  virtual void on_walk_started() {}
  virtual world::Pose2D pose() const = 0;
  virtual PoseUncertainty uncertainty() const = 0;
};

// A particle filter's estimate as a tracker's uncertainty: the larger position sd of its covariance (the major
// axis) and its heading sd.
PoseUncertainty filter_spread(const localization::PoseEstimate& estimate);
// The same, never below `floor` in either part (a filter's spread understates its error).
PoseUncertainty floored_spread(const localization::PoseEstimate& estimate, const PoseUncertainty& floor);

// How fast odometry's error grows (one sigma): for legs that slip, a share of the distance walked and turned.
// The defaults are an ERS-7 walk's (slip of 6% of the distance, 8% of the turn, drift of 3.4° a metre).
struct DeadReckoningOptions {
  double position_sd_per_mm = 0.06;
  double position_sd_per_rad = 10;
  double heading_sd_per_rad = 0.08;
  double heading_sd_per_mm = 0.00006;
};

// Integrates odometry; ignores frames. Within a walk the sd grows linearly with the distance walked and turned
// (the legs slip by a scale drawn per walk, so its per-frame pieces add as sds); walks add as variances; the
// heading error of earlier walks turns into position error as the robot walks on.
// Refers to `robot`, which must outlive it.
class DeadReckoning final : public PoseTracker {
 public:
  explicit DeadReckoning(agent::Robot& robot, const DeadReckoningOptions& options = {})
      : robot_(robot), options_(options) {}

  void start_at(const world::Pose2D& start) override;
  std::optional<agent::CameraFrame> next_frame(const color::ColorMap* known) override;
  void on_walk_started() override;
  world::Pose2D pose() const override { return pose_; }
  PoseUncertainty uncertainty() const override;

 private:
  agent::Robot& robot_;
  DeadReckoningOptions options_;
  world::Pose2D pose_;
  PoseUncertainty earlier_variance_;  // of the finished walks (mm², rad²)
  PoseUncertainty walk_sd_;           // of the current walk
};

}  // namespace autocolor::learning
