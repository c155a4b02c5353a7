#pragma once
// What the loop thread saw and decided in one frame, published whole and never changed afterwards:
// REST handlers and the live stream read it without locking the loop (DESIGN §4).

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "core/color/color_map.hpp"
#include "core/color/ycbcr.hpp"
#include "core/localization/particle_filter.hpp"
#include "core/world/pose.hpp"
#include "server/daemon/simulation_access.hpp"

namespace autocolor::daemon {

struct Detection {
  std::string object_id;  // the field object it was matched to, empty when unmatched
  std::string color;      // label name of the blob
  cv::Rect box;           // pixels
};

struct Particle {
  world::Pose2D pose;
  double weight = 0;
};

// One illumination's part of the every-0.5 s test (Algorithm 1 line 14).
struct IlluminationDistance {
  std::string illumination_id;
  double average_distance = 0;  // dAvg to the illumination's histogram set
  double mean = 0;              // the Gaussian of leave-one-out averages the bound comes from
  double upper_bound = 0;       // its one-sided 95% bound
  bool within_range = false;
};

struct IlluminationTest {
  double robot_time_s = 0;
  std::vector<IlluminationDistance> distances;
  std::string current_illumination_id;
};

// Wall time of the frame's stages. `vision_localization` is one agent::LocalizingRobot step beyond the capture:
// segmentation, object recognition and the particle filter's predict and update, which core/ runs in one call
// (core reads no clocks, so it cannot split it).
struct StageTimes {
  double capture_ms = 0, vision_localization_ms = 0, illumination_ms = 0;
};

enum class LoopState { Starting, Running, Ended, Stopped };
const char* name_of(LoopState state);

struct Snapshot {
  std::uint64_t sequence = 0;  // frames processed, from 1
  double robot_time_s = 0;
  double unix_time_s = 0;  // wall clock when the frame was processed (stream timestamps)
  LoopState state = LoopState::Starting;
  std::string source_kind;  // "simulated", "camera", "recorded"

  color::YccImage frame;      // owned copy
  color::LabelImage labels;   // the frame segmented with `color_map`
  std::shared_ptr<const color::ColorMap> color_map;
  std::string color_map_origin;  // how the map in use came about, e.g. "baseline map from simulator labels"
  std::string current_illumination_id;

  std::vector<Detection> detections;
  std::optional<localization::PoseEstimate> pose_estimate;  // the particle filter's mean and covariance
  std::vector<Particle> particles;  // an even subsample of the filter's
  std::optional<world::Pose2D> true_pose;  // simulation only
  std::optional<Lighting> lighting;        // simulation only
  std::vector<world::Pose2D> planned_path;
  std::optional<IlluminationTest> illumination_test;  // the latest; its time tells when it was made

  double frame_rate_hz = 0;  // measured over the last second of wall time
  StageTimes stage_times;
};

// The latest snapshot, swapped whole by the loop and read by any thread.
class SnapshotBox {
 public:
  void publish(std::shared_ptr<const Snapshot> snapshot) { latest_.store(std::move(snapshot)); }
  std::shared_ptr<const Snapshot> latest() const { return latest_.load(); }

 private:
  std::atomic<std::shared_ptr<const Snapshot>> latest_;
};

}  // namespace autocolor::daemon
