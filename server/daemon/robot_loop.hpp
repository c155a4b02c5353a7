#pragma once
// The loop thread: owns the robot, paces itself at the camera's rate (× a speed factor in simulation),
// applies queued commands between frames, runs the per-frame pipeline (agent::LocalizingRobot: vision and the
// particle filter; then Algorithm 1 through agent::IlluminationAdapter) and publishes a snapshot per frame.
// Learning sessions (Algorithm 2) run on it too, through the same localizing robot, frame by frame.

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <thread>

#include "core/agent/illumination_adapter.hpp"
#include "core/agent/localizing_robot.hpp"
#include "core/agent/robot.hpp"
#include "core/learning/learning_session.hpp"
#include "core/world/field.hpp"
#include "server/daemon/commands.hpp"
#include "server/daemon/event_log.hpp"
#include "server/daemon/illumination_catalog.hpp"
#include "server/daemon/illumination_writer.hpp"
#include "server/daemon/jobs.hpp"
#include "server/daemon/lens_persistence.hpp"
#include "server/daemon/learning_planner.hpp"
#include "server/daemon/metrics.hpp"
#include "server/daemon/snapshot.hpp"

namespace autocolor::daemon {

struct LoopOptions {
  double speed = 1.0;                    // simulated seconds per wall second (simulated sources only)
  bool wander = true;                    // walk a square and sweep the head when not learning
  std::uint64_t seed = 1;                // of the particle filter's and the learning sessions' generator
  std::size_t max_streamed_particles = 200;  // the snapshot carries an even subsample of the filter's particles
  // The robot's own localization: the landmarks and the painted lines (a learning session starts from its
  // belief, and the lines keep it within centimetres where landmarks alone drifted by decimetres).
  agent::LocalizingRobotOptions localizer = [] {
    agent::LocalizingRobotOptions lines_and_landmarks;
    lines_and_landmarks.use_lines = true;
    return lines_and_landmarks;
  }();
  agent::IlluminationAdapterOptions adapter;  // Algorithm 1 (mode, 0.5 s test period, minor-change detector)
  // A minor revision of the map in use is stored at most this often (robot time), and when the loop leaves it.
  double revision_period_s = 5.0;
  learning::SessionOptions session;
  // A new illumination the adapter finds within this much robot time after the last session ended is not
  // learned (the adapter reports the learning failed and keeps the map in use): a guard against relearning
  // over and over when the learned statistics do not cover what the robot sees next.
  double min_adapter_session_interval_s = 120;
  // Before anything else, a robot that can move and knows its start pose measures its lens's vignetting on the
  // near carpet and the lines (learning::calibrate_camera); every frame after is corrected, so maps are learned
  // and used on frames whose corners look like their centres. With a store the calibration is kept: a channel
  // once measured keeps its gain (color::update_lens_calibration), and a complete one is not measured again.
  bool calibrate_camera = true;

  std::string validation_error() const;  // empty when valid
};

// Where the robot is and what it may see: the particle filter starts at `start_pose` (the paper's known start,
// or a fixed camera's pose) or, without one, spread over the whole field.
struct LoopWorld {
  world::FieldStructure field;
  std::optional<world::Pose2D> start_pose;
};

// What the loop shares with the rest of the daemon; all of it thread-safe.
struct LoopChannels {
  CommandQueue& commands;
  SnapshotBox& snapshots;
  EventLog& events;
  Metrics& metrics;
  IlluminationCatalog& catalog;
  IlluminationWriter& writer;
  JobRunner& jobs;  // a learning the adapter starts shows as a job
  LensCalibrationPersistence* lens = nullptr;  // the store's; null: calibrated anew at every start
};

class RobotLoop {
 public:
  // `simulation` is null for real sources. Everything given must outlive the loop.
  RobotLoop(agent::Robot& robot, SimulationAccess* simulation, LoopWorld world, const LoopOptions& options,
            LoopChannels channels, const LearningPlanner& planner);
  ~RobotLoop();

  // The stored illumination in use at the start (the adapter knows every stored one); call before start().
  // Without one, the newest stored illumination; with none stored, no colors are known until one is learned.
  void prefer(IlluminationId illumination) { preferred_ = illumination; }
  void start();
  // Stops the thread after the frame in progress (a learning session stops at its next frame); idempotent.
  void stop();

 private:
  class Run;

  agent::Robot& robot_;
  SimulationAccess* simulation_;
  LoopWorld world_;
  LoopOptions options_;
  LoopChannels channels_;
  const LearningPlanner& planner_;
  std::optional<IlluminationId> preferred_;
  std::atomic<bool> stop_requested_{false};
  std::thread thread_;
};

}  // namespace autocolor::daemon
