#pragma once
// The learning session's pose from a particle filter fed with whatever the colors known so far make visible:
// points on the painted lines once green and white are known (after the start scan), and the landmarks whose
// colors are all known. Odometry moves the filter; its spread is the uncertainty. Unlike LocalizingTracker
// (landmarks only, through agent::LocalizingRobot), the lines bound the pose error from the first planned move.

#include <random>
#include <vector>

#include "core/learning/pose_tracker.hpp"
#include "core/localization/line_map.hpp"
#include "core/localization/particle_filter.hpp"
#include "core/vision/pipeline.hpp"
#include "core/world/field.hpp"

namespace autocolor::learning {

struct KnownColorTrackerOptions {
  // No random resets: the session starts at a known pose and only tracks it. With Augmented MCL's resets (meant
  // for a kidnapped robot) the estimate was up to 4.8 m and 117° off at a look in the Table I runs; without them
  // at most 0.42 m and 8° (docs/results-table1.md).
  localization::ParticleFilterOptions filter = [] {
    localization::ParticleFilterOptions tracking;
    tracking.max_reset_share = 0;
    return tracking;
  }();
  vision::RecognitionOptions recognition;
  world::HeadGeometry head_geometry;
  Eigen::Vector3d start_sd{20, 20, world::deg_to_rad(2)};  // (mm, mm, rad) around the known start pose
  double min_landmark_confidence = 0.2;
  bool use_lines = true;
  // The filter's spread understates its error (it does not know the gait's slip is drawn per walk): the
  // uncertainty reported is never below this.
  PoseUncertainty min_uncertainty{40, world::deg_to_rad(2)};
};

// Refers to `robot` and `rng`, which must outlive it. The camera's intrinsics come from robot.describe().
class KnownColorTracker final : public PoseTracker {
 public:
  KnownColorTracker(agent::Robot& robot, const world::FieldStructure& field, std::mt19937_64& rng,
                    const KnownColorTrackerOptions& options = {});

  void start_at(const world::Pose2D& start) override;
  std::optional<agent::CameraFrame> next_frame(const color::ColorMap* known) override;
  world::Pose2D pose() const override { return estimate_.mean; }
  // The larger position sd of the filter's covariance (its major axis) and its heading sd, floored.
  PoseUncertainty uncertainty() const override;
  // What the last frame showed under the known colors (labels, objects, line points); stale when nothing was known.
  const vision::VisionPipeline& vision() const { return vision_; }
  const localization::ParticleFilter& filter() const { return filter_; }
  const localization::PoseEstimate& estimate() const { return estimate_; }

 private:
  agent::Robot& robot_;
  std::mt19937_64& rng_;
  KnownColorTrackerOptions options_;
  vision::VisionPipeline vision_;
  localization::ParticleFilter filter_;
  localization::LineMap lines_;
  localization::PoseEstimate estimate_;
  std::vector<localization::LandmarkObservation> landmarks_;
  std::vector<Eigen::Vector2d> line_points_;
};

}  // namespace autocolor::learning
