#pragma once
// The loop thread: owns the robot, paces itself at the camera's rate (× a speed factor in simulation),
// applies queued commands between frames, runs the per-frame pipeline and publishes a snapshot per frame.

#include <atomic>
#include <memory>
#include <thread>

#include "core/agent/robot.hpp"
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
  RobotLoop(agent::Robot& robot, SimulationAccess* simulation, const LoopOptions& options, LoopChannels channels);
  ~RobotLoop();

  // The illumination whose color map the loop starts with; call before start().
  void use(std::shared_ptr<const IlluminationEntry> illumination);
  void start();
  // Stops the thread after the frame in progress; idempotent.
  void stop();

 private:
  class Pipeline;
  void run();

  agent::Robot& robot_;
  SimulationAccess* simulation_;
  LoopOptions options_;
  LoopChannels channels_;
  std::shared_ptr<const IlluminationEntry> initial_;
  std::atomic<bool> stop_requested_{false};
  std::thread thread_;
};

}  // namespace autocolor::daemon
