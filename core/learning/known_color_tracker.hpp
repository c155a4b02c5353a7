#pragma once
// The learning session's pose from a localizing robot of its own (core/agent) fed with whatever the colors known
// so far make visible: points on the painted lines once green and white are known (after the start scan), and
// the landmarks whose colors are all known. Odometry moves the filter; its spread is the uncertainty. Unlike
// LocalizingTracker (landmarks only, through the caller's agent::LocalizingRobot), the lines bound the pose
// error from the first planned move.

#include <random>

#include "core/agent/localizing_robot.hpp"
#include "core/learning/learning_session.hpp"
#include "core/learning/pose_tracker.hpp"
#include "core/world/field.hpp"

namespace autocolor::learning {

struct KnownColorTrackerOptions {
  // No random resets: the session starts at a known pose and only tracks it. With Augmented MCL's resets (meant
  // for a kidnapped robot) the estimate was up to 4.8 m and 117° off at a look in the Table I runs; without them
  // at most 0.42 m and 8° (docs/results-table1.md). Lines on.
  agent::LocalizingRobotOptions localizer = [] {
    agent::LocalizingRobotOptions tracking;
    tracking.filter.max_reset_share = 0;
    tracking.use_lines = true;
    return tracking;
  }();
  // The filter's spread understates its error (it does not know the gait's slip is drawn per walk): the
  // uncertainty reported is never below this.
  PoseUncertainty min_uncertainty{40, world::deg_to_rad(2)};
};

// Refers to `robot` and `rng`, which must outlive it. The camera's intrinsics come from robot.describe().
class KnownColorTracker final : public PoseTracker {
 public:
  KnownColorTracker(agent::Robot& robot, const world::FieldStructure& field, std::mt19937_64& rng,
                    const KnownColorTrackerOptions& options = {});

  void start_at(const world::Pose2D& start) override { localizer_.start_at(start, rng_); }
  std::optional<agent::CameraFrame> next_frame(const color::ColorMap* known) override;
  world::Pose2D pose() const override { return localizer_.believed_pose(); }
  // The larger position sd of the filter's covariance (its major axis) and its heading sd, floored.
  PoseUncertainty uncertainty() const override;
  // What the last frame showed under the known colors (labels, objects, line points); stale when nothing was known.
  const vision::VisionPipeline& vision() const { return localizer_.vision(); }
  const localization::ParticleFilter& filter() const { return localizer_.filter(); }
  const localization::PoseEstimate& estimate() const { return localizer_.estimate(); }

 private:
  std::mt19937_64& rng_;
  PoseUncertainty min_uncertainty_;
  agent::LocalizingRobot localizer_;
};

// Where a session starts when the robot only believes its pose (the daemon relearning a light where it stands):
// the localizer's estimate, with its spread floored as this tracker floors its own.
SessionStart believed_start(const localization::PoseEstimate& estimate, const KnownColorTrackerOptions& options = {});

}  // namespace autocolor::learning
