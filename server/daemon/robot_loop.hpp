#pragma once
// The loop thread: owns the robot, paces itself at the camera's rate (× a speed factor in simulation),
// applies queued commands between frames, runs the per-frame pipeline (agent::LocalizingRobot: vision and the
// particle filter, then the illumination test) and publishes a snapshot per frame.

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <thread>

#include "core/agent/robot.hpp"
#include "core/world/field.hpp"
#include "server/daemon/commands.hpp"
#include "server/daemon/event_log.hpp"
#include "server/daemon/illumination_catalog.hpp"
#include "server/daemon/metrics.hpp"
#include "server/daemon/snapshot.hpp"

namespace autocolor::daemon {

struct LoopOptions {
  double speed = 1.0;                    // simulated seconds per wall second (simulated sources only)
  double illumination_test_period_s = 0.5;  // robot time between major-change tests (Algorithm 1)
  bool wander = true;                    // walk a square and sweep the head while no planner drives the robot
  std::uint64_t seed = 1;                // of the particle filter's generator
  std::size_t max_streamed_particles = 200;  // the snapshot carries an even subsample of the filter's particles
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
};

class RobotLoop {
 public:
  // `simulation` is null for real sources. Both must outlive the loop.
  RobotLoop(agent::Robot& robot, SimulationAccess* simulation, LoopWorld world, const LoopOptions& options,
            LoopChannels channels);
  ~RobotLoop();

  // The illumination whose color map the loop starts with; call before start().
  void use(std::shared_ptr<const IlluminationEntry> illumination);
  void start();
  // Stops the thread after the frame in progress; idempotent.
  void stop();

 private:
  void run();

  agent::Robot& robot_;
  SimulationAccess* simulation_;
  LoopWorld world_;
  LoopOptions options_;
  LoopChannels channels_;
  std::shared_ptr<const IlluminationEntry> initial_;
  std::atomic<bool> stop_requested_{false};
  std::thread thread_;
};

}  // namespace autocolor::daemon
