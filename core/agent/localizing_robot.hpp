#pragma once
// The localizing robot: per camera frame, the legs' odometry moves the particle filter, the frame goes through
// the vision pipeline with the color map in use, the recognised landmarks update the filter. One building block
// for the daemon's loop, the experiments and the learning session, over any agent::Robot.

#include <optional>
#include <random>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/agent/robot.hpp"
#include "core/color/color_map.hpp"
#include "core/localization/line_map.hpp"
#include "core/localization/particle_filter.hpp"
#include "core/vision/objects.hpp"
#include "core/vision/pipeline.hpp"
#include "core/world/field.hpp"

namespace autocolor::agent {

struct LocalizingRobotOptions {
  localization::ParticleFilterOptions filter;
  vision::RecognitionOptions recognition;
  world::HeadGeometry head_geometry;
  Eigen::Vector3d start_sd{20, 20, world::deg_to_rad(2)};  // (mm, mm, rad) around a known start pose
  double min_landmark_confidence = 0.2;
  // The points the map finds on the painted lines update the filter too (after the landmarks), as the paper's
  // localization uses green and white: a learning session tracks its pose so, and so does the daemon. Off, the
  // landmarks alone localize (the localization experiment, Table I).
  bool use_lines = false;
  // While the legs walk, the gait shakes the camera (about ±2° of pitch, ±1.4° of roll), and a line point's
  // ground position moves by about range² / camera height × the pitch, the same way for the whole frame: this
  // much sd per mm² of range is added to the filter's line noise then (0.035 rad over ≈ 280 mm). On heldout-16's
  // walks, at the true pose, points within 0.8 m lay 37 mm from the nearest line on average, at 0.8–1.2 m 69 mm, at
  // 1.2–1.6 m 107 mm, at 1.6–2.0 m 167 mm; standing, within 15 mm out to 3.6 m. Weighed as if standing, the far
  // ones had turned a belief 22° off in one 1 m leg; left out, a belief walked on past a body stopped by a robot.
  double walking_shake_sd_per_mm2 = 0.000125;
};

// What one step saw and concluded. `objects` and `observations` refer to the localizing robot's buffers and
// stay valid until its next step.
struct LocalizedFrame {
  CameraFrame frame;
  world::Pose2D odometry;  // the legs' motion since the previous step, in the robot frame then
  const vision::FrameObjects* objects = nullptr;  // nullptr when the step ran without a color map
  std::span<const localization::LandmarkObservation> observations;  // found, whether trusted or not
  localization::PoseEstimate estimate;
};

// Refers to `robot`, which must outlive it. Not thread-safe. After the first frame a step allocates nothing
// beyond what the robot allocates to deliver the frame.
class LocalizingRobot {
 public:
  // The camera's intrinsics come from robot.describe(). Throws std::invalid_argument for invalid filter options or
  // a negative walking_shake_sd_per_mm2.
  LocalizingRobot(Robot& robot, world::FieldStructure structure, const LocalizingRobotOptions& options = {});

  // The robot stands at the known `pose` (the paper's known start): particles around it, pending odometry dropped.
  void start_at(const world::Pose2D& pose, std::mt19937_64& rng);
  // The robot knows nothing of where it is: particles over the whole field.
  void start_lost(std::mt19937_64& rng);

  // The filter as it is now becomes the one return_to_checkpoint() goes back to; odometry from here on is summed.
  void set_checkpoint();
  // The filter as it was at the last checkpoint (or the last start), moved by all the odometry since: what it
  // would be had no landmark been seen since then.
  void return_to_checkpoint(std::mt19937_64& rng);
  // Whether what the map finds (landmarks, line points) updates the filter; it does unless told otherwise. A map
  // under a light it was not learned for labels other colors' pixels, and what it then finds pulls the filter
  // away. Frames are still segmented and recognised for whoever reads them.
  void set_observations_trusted(bool trusted) { observations_trusted_ = trusted; }
  bool observations_trusted() const { return observations_trusted_; }

  // Takes the next frame and localizes with it. `map` (its labels must follow the field colors, else
  // std::invalid_argument) segments the frame; nullptr: no colors known yet, odometry only. What it finds
  // updates the filter while that is trusted.
  // Returns nullptr when the robot's source has ended; else this step, valid until the next one.
  const LocalizedFrame* step(const color::ColorMap* map, std::mt19937_64& rng);

  const localization::PoseEstimate& estimate() const { return last_.estimate; }
  world::Pose2D believed_pose() const { return last_.estimate.mean; }
  Robot& robot() { return robot_; }
  const world::FieldStructure& structure() const { return vision_.recognizer().structure(); }
  const localization::ParticleFilter& filter() const { return filter_; }
  const vision::VisionPipeline& vision() const { return vision_; }

 private:
  Robot& robot_;
  LocalizingRobotOptions options_;
  vision::VisionPipeline vision_;
  localization::ParticleFilter filter_;
  std::vector<localization::LandmarkObservation> observations_;
  std::optional<localization::LineMap> lines_;  // with use_lines
  std::vector<Eigen::Vector2d> line_points_;
  LocalizedFrame last_;
  localization::ParticleFilter checkpoint_;
  world::Pose2D odometry_since_checkpoint_;
  bool observations_trusted_ = true;
};

}  // namespace autocolor::agent
