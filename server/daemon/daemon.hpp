#pragma once
// The robot daemon (DESIGN §4): the loop thread over a robot, the REST API with the dashboard, and the
// live stream, sharing snapshots, a command queue, the event log, the illumination catalog and jobs.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/agent/robot.hpp"
#include "core/world/field.hpp"
#include "server/daemon/event_log.hpp"
#include "server/daemon/illumination_catalog.hpp"
#include "server/daemon/learning_planner.hpp"
#include "server/daemon/robot_loop.hpp"

namespace autocolor::daemon {

struct DaemonOptions {
  std::string listen_address = "127.0.0.1";
  std::uint16_t http_port = 8080;  // 0: any free port
  std::uint16_t ws_port = 8765;    // 0: any free port
  std::string token;  // required when listen_address is not loopback
  std::filesystem::path web_root;
  std::size_t max_body_bytes = 8u << 20;
  LoopOptions loop;
  std::uint64_t seed = 1;
  // The simulated robot starts from a map trained on simulator labels (the paper's hand-labelled baseline)
  // instead of learning its colors itself.
  bool baseline = false;
};

// Options that make no sense together, named; empty when valid.
std::string validation_error(const DaemonOptions& options);
bool is_loopback(const std::string& address);

struct DaemonParts {
  std::unique_ptr<agent::Robot> robot;
  SimulationAccess* simulation = nullptr;            // the same object as robot when simulated, else null
  IlluminationPersistence* persistence = nullptr;     // the store; null keeps illuminations in memory
  LensCalibrationPersistence* lens_persistence = nullptr;  // the store; null calibrates the lens at every start
  std::optional<world::FieldStructure> field;          // the field the robot is on (simulation: the scenario's); required
  std::optional<world::Pose2D> start_pose;             // where the particle filter starts; none: anywhere on the field
  std::function<void(const Event&)> on_event;          // sees every event (the store's writer); may be empty
  std::optional<PlannerModels> planner_models;         // the global planner's; none: structure-derived plans
};

class Daemon {
 public:
  // Starts the loop, the HTTP server and the stream. On an empty store a robot that can move starts with no
  // color knowledge and a learn job (docs/daemon.md). Throws std::invalid_argument for invalid options,
  // PlannerModelError for models that do not fit the field and std::runtime_error when a port is taken.
  Daemon(const DaemonOptions& options, DaemonParts parts);
  ~Daemon();

  std::uint16_t http_port() const;
  std::uint16_t ws_port() const;
  std::string starting_map() const;  // what the loop started with, one line
  // Stops the loop, the servers and any job; idempotent.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autocolor::daemon
