#pragma once
// The REST API under /api/v1 (docs/api.md), /metrics, and the dashboard's static files, over cpp-httplib.
// Handlers only read snapshots and the catalog, enqueue commands and start jobs.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "core/world/field.hpp"
#include "server/daemon/commands.hpp"
#include "server/daemon/event_log.hpp"
#include "server/daemon/illumination_catalog.hpp"
#include "server/daemon/jobs.hpp"
#include "server/daemon/live_stream.hpp"
#include "server/daemon/metrics.hpp"
#include "server/daemon/snapshot.hpp"

namespace autocolor::daemon {

struct HttpOptions {
  std::string address = "127.0.0.1";
  std::uint16_t port = 8080;  // 0 picks a free one
  std::string token;          // when set, POST and DELETE need "Authorization: Bearer <token>"
  std::filesystem::path web_root;  // holds public/ (served at /) and node_modules/uplot/dist (at /vendor/uplot/)
  std::size_t max_body_bytes = 8u << 20;
};

// Everything the handlers touch; all thread-safe. `simulation` may be null (then lighting answers 409); the
// handlers only test whether it is there.
struct ApiContext {
  SnapshotBox& snapshots;
  CommandQueue& commands;
  EventLog& events;
  Metrics& metrics;
  IlluminationCatalog& catalog;
  JobRunner& jobs;
  const SimulationAccess* simulation = nullptr;
  const LiveStreamServer* stream = nullptr;  // for client figures; may be null
  const world::FieldStructure* field = nullptr;  // the field the robot is given, for the map; may be null
  double speed = 1.0;
  bool can_learn = true;  // the robot can move (learning walks it); else POST /learn answers 409
};

class HttpApi {
 public:
  // Binds and starts serving on its own threads; throws std::runtime_error naming the address on failure.
  HttpApi(const HttpOptions& options, ApiContext context);
  ~HttpApi();
  std::uint16_t port() const;
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autocolor::daemon
