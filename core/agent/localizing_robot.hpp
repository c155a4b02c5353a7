#pragma once
// The localizing robot: per camera frame, the legs' odometry moves the particle filter, the frame goes through
// the vision pipeline with the color map in use, the recognised landmarks update the filter. One building block
// for the daemon's loop, the experiments and the learning session, over any agent::Robot.

#include <random>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/agent/robot.hpp"
#include "core/color/color_map.hpp"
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
};

// What one step saw and concluded. `objects` and `observations` refer to the localizing robot's buffers and
// stay valid until its next step.
struct LocalizedFrame {
  CameraFrame frame;
  world::Pose2D odometry;  // the legs' motion since the previous step, in the robot frame then
  const vision::FrameObjects* objects = nullptr;  // nullptr when the step ran without a color map
  std::span<const localization::LandmarkObservation> observations;
  localization::PoseEstimate estimate;
};

// Refers to `robot`, which must outlive it. Not thread-safe. After the first frame a step allocates nothing
// beyond what the robot allocates to deliver the frame.
class LocalizingRobot {
 public:
  // The camera's intrinsics come from robot.describe(). Throws std::invalid_argument for invalid filter options.
  LocalizingRobot(Robot& robot, world::FieldStructure structure, const LocalizingRobotOptions& options = {});

  // The robot stands at the known `pose` (the paper's known start): particles around it, pending odometry dropped.
  void start_at(const world::Pose2D& pose, std::mt19937_64& rng);
  // The robot knows nothing of where it is: particles over the whole field.
  void start_lost(std::mt19937_64& rng);

  // Takes the next frame and localizes with it. `map` (its labels must follow the field colors, else
  // std::invalid_argument) segments the frame; nullptr: no colors known yet, odometry only.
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
  LocalizedFrame last_;
};

}  // namespace autocolor::agent
