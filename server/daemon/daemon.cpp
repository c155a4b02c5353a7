#include "server/daemon/daemon.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "server/daemon/baseline.hpp"
#include "server/daemon/http_api.hpp"
#include "server/daemon/illumination_writer.hpp"
#include "server/daemon/learn_job.hpp"
#include "server/daemon/live_stream.hpp"
#include "server/daemon/stream_channels.hpp"

namespace autocolor::daemon {
namespace {

std::string baseline_name(const Lighting& lighting) {
  char text[64];
  std::snprintf(text, sizeof text, "baseline %.0f lux %.0f K", lighting.lux, lighting.cct_k);
  return text;
}

}  // namespace

bool is_loopback(const std::string& address) {
  return address == "localhost" || address == "::1" || address.rfind("127.", 0) == 0;
}

std::string validation_error(const DaemonOptions& options) {
  if (!is_loopback(options.listen_address) && options.token.empty()) {
    return "--listen " + options.listen_address + " is not a loopback address: give --token so that mutating calls "
           "and the stream need it";
  }
  if (!(options.loop.speed > 0 && options.loop.speed <= 100)) return "--speed must lie in (0, 100]";
  if (const std::string error = options.loop.validation_error(); !error.empty()) return error;
  if (options.http_port != 0 && options.http_port == options.ws_port) return "--http-port and --ws-port must differ";
  return {};
}

struct Daemon::Impl {
  DaemonOptions options;
  DaemonParts parts;
  CommandQueue commands;
  SnapshotBox snapshots;
  EventLog events;
  Metrics metrics;
  IlluminationCatalog catalog;
  IlluminationWriter writer;
  JobRunner jobs;
  LearningPlanner planner;
  std::string starting_map;
  std::unique_ptr<RobotLoop> loop;
  std::unique_ptr<LiveStreamServer> stream;
  std::unique_ptr<HttpApi> http;

  Impl(const DaemonOptions& opts, DaemonParts p)
      : options(opts),
        parts(std::move(p)),
        catalog(parts.persistence),
        writer(catalog),
        planner(*parts.field, std::move(parts.planner_models)) {}

  // With --baseline the simulated source starts from a map trained on its labels, reused from the store when
  // the same light was learned before.
  std::shared_ptr<const IlluminationEntry> baseline_illumination() {
    const Lighting lighting = parts.simulation->lighting();
    const std::string name = baseline_name(lighting);
    if (auto stored = catalog.find_by_name(name)) {
      starting_map = kBaselineOrigin + std::string(" (stored, '") + name + "')";
      return stored;
    }
    const auto frames = parts.simulation->render_labelled_frames(lighting, kBaselineFrameCount, options.seed);
    LearnedIllumination learned = learn_from_labelled_frames(frames, options.seed);
    IlluminationEntry entry;
    entry.name = name;
    entry.created_unix_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    entry.created_robot_s = parts.robot->now();
    entry.learned_how = "labelled";
    entry.origin = kBaselineOrigin;
    entry.statistics = learned.statistics;
    entry.color_map = learned.color_map;
    starting_map = kBaselineOrigin + std::string(" (") + std::to_string(kBaselineFrameCount) + " frames, '" + name + "')";
    return catalog.add(std::move(entry));
  }

  // What the loop starts with: the baseline when asked for, else what is stored (the newest in use), else nothing
  // and a learn job, so that the robot learns its colors by itself.
  void choose_start() {
    if (options.baseline && parts.simulation) {
      loop->prefer(baseline_illumination()->id);
      return;
    }
    const auto entries = catalog.entries();
    if (!entries.empty()) {
      starting_map = "stored illuminations (" + std::to_string(entries.size()) + "), the newest in use";
      return;
    }
    if (!parts.robot->describe().can_move) {
      starting_map = "no color map yet (this source cannot move to learn one: import one)";
      return;
    }
    auto ticket = std::make_shared<LearnTicket>();
    const auto job = start_learn_job(jobs, "no color knowledge yet", ticket);
    commands.push(LearnIllumination{"", ticket});
    starting_map = "no color knowledge: learning its colors autonomously (job " + std::to_string(job->id) + ")";
  }
};

Daemon::Daemon(const DaemonOptions& options, DaemonParts parts) {
  if (const std::string error = validation_error(options); !error.empty()) throw std::invalid_argument(error);
  if (!parts.robot) throw std::invalid_argument("the daemon needs a robot");
  if (!parts.field) throw std::invalid_argument("the daemon needs the field the robot is on");
  if (options.baseline && !parts.simulation) throw std::invalid_argument("--baseline needs the simulated source");
  impl_ = std::make_unique<Impl>(options, std::move(parts));
  Impl& d = *impl_;
  if (d.parts.on_event) d.events.set_listener(d.parts.on_event);

  LoopOptions loop_options = options.loop;
  loop_options.seed = options.seed;
  // The baseline map is trained on the simulator's raw labelled frames, so the loop must see raw frames too.
  loop_options.calibrate_camera = loop_options.calibrate_camera && !options.baseline;
  d.loop = std::make_unique<RobotLoop>(
      *d.parts.robot, d.parts.simulation, LoopWorld{*d.parts.field, d.parts.start_pose}, loop_options,
      LoopChannels{d.commands, d.snapshots, d.events, d.metrics, d.catalog, d.writer, d.jobs, d.parts.lens_persistence},
      d.planner);
  d.choose_start();

  LiveStreamOptions stream_options;
  stream_options.address = options.listen_address;
  stream_options.port = options.ws_port;
  stream_options.token = options.token;
  d.stream = LiveStreamServer::start(stream_options, make_snapshot_stream_source(d.snapshots, d.events));

  HttpOptions http_options{options.listen_address, options.http_port, options.token, options.web_root,
                           options.max_body_bytes};
  d.http = std::make_unique<HttpApi>(http_options, ApiContext{d.snapshots, d.commands, d.events, d.metrics, d.catalog,
                                                              d.jobs, d.parts.simulation, d.stream.get(),
                                                              d.parts.field ? &*d.parts.field : nullptr,
                                                              options.loop.speed, d.parts.robot->describe().can_move});
  d.events.append(EventLevel::Info, "daemon", "started with " + d.starting_map);
  d.loop->start();
}

Daemon::~Daemon() { stop(); }

std::uint16_t Daemon::http_port() const { return impl_->http->port(); }
std::uint16_t Daemon::ws_port() const { return impl_->stream->port(); }
std::string Daemon::starting_map() const { return impl_->starting_map; }

void Daemon::stop() {
  if (!impl_) return;
  impl_->http->stop();
  impl_->loop->stop();  // a learning session stops at its next frame, and its job fails
  impl_->jobs.join();
  impl_->stream->stop();
}

}  // namespace autocolor::daemon
