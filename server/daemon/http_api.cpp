#include "server/daemon/http_api.hpp"

#include <httplib.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "server/daemon/colormap_slice.hpp"
#include "server/daemon/learn_job.hpp"

namespace autocolor::daemon {
namespace {

using Json = nlohmann::json;

void send_json(httplib::Response& res, int status, const Json& body) {
  res.status = status;
  res.set_content(body.dump(), "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& code, const std::string& message) {
  send_json(res, status, {{"error", {{"code", code}, {"message", message}}}});
}

// The request's body as a JSON object; on failure answers 400 and returns nothing. An empty body is {}.
std::optional<Json> json_object_body(const httplib::Request& req, httplib::Response& res) {
  if (req.body.empty()) return Json::object();
  Json body = Json::parse(req.body, nullptr, false);
  if (body.is_discarded()) {
    send_error(res, 400, "invalid_json", "the request body is not valid JSON");
    return std::nullopt;
  }
  if (!body.is_object()) {
    send_error(res, 400, "invalid_request", "the request body must be a JSON object");
    return std::nullopt;
  }
  return body;
}

// A required number field within [low, high]; answers 400 naming the field otherwise.
std::optional<double> number_field(const Json& body, const char* name, double low, double high, httplib::Response& res) {
  if (!body.contains(name)) {
    send_error(res, 400, "invalid_request", std::string("'") + name + "' is required");
    return std::nullopt;
  }
  if (!body[name].is_number() || !std::isfinite(body[name].get<double>())) {
    send_error(res, 400, "invalid_request", std::string("'") + name + "' must be a number");
    return std::nullopt;
  }
  const double value = body[name].get<double>();
  if (value < low || value > high) {
    char message[160];
    std::snprintf(message, sizeof message, "'%s' must lie in [%g, %g], got %g", name, low, high, value);
    send_error(res, 400, "invalid_request", message);
    return std::nullopt;
  }
  return value;
}

std::optional<std::int64_t> id_parameter(const std::string& text) {
  if (text.empty() || text.size() > 18) return std::nullopt;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
  }
  return std::stoll(text);
}

Json pose_json(const world::Pose2D& pose) { return {{"x_mm", pose.x}, {"y_mm", pose.y}, {"theta_rad", pose.theta}}; }

// The particle filter's mean with its spread: standard deviations and the covariance of (x mm, y mm, θ rad).
Json estimate_json(const localization::PoseEstimate& estimate) {
  Json body = pose_json(estimate.mean);
  const Eigen::Matrix3d& c = estimate.covariance;
  body["sd_x_mm"] = std::sqrt(c(0, 0));
  body["sd_y_mm"] = std::sqrt(c(1, 1));
  body["sd_theta_rad"] = std::sqrt(c(2, 2));
  body["covariance"] = {{c(0, 0), c(0, 1), c(0, 2)}, {c(1, 0), c(1, 1), c(1, 2)}, {c(2, 0), c(2, 1), c(2, 2)}};
  return body;
}

Json gaussian_json(const illumination::DistanceGaussian& g) { return {{"mean", g.mean}, {"sd", g.sd}}; }

Json illumination_json(const IlluminationEntry& entry, bool in_use) {
  Json colors = Json::array();
  for (const auto& model : entry.color_map->models()) {
    colors.push_back({{"label", entry.color_map->label_names()[model.label]},
                      {"model", std::holds_alternative<color::GaussianModel>(model.model) ? "gaussian" : "histogram"}});
  }
  return {{"id", entry.id},
          {"name", entry.name},
          {"created_unix_s", entry.created_unix_s},
          {"created_robot_s", entry.created_robot_s},
          {"learned_how", entry.learned_how},
          {"origin", entry.origin},
          {"in_use", in_use},
          {"histograms", entry.statistics->histograms().size()},
          {"pairwise_distances", gaussian_json(entry.statistics->pairwise_distances())},
          {"average_distances", gaussian_json(entry.statistics->average_distances())},
          {"upper_bound", entry.statistics->upper_bound()},
          {"colors", colors}};
}

Json job_json(const JobStatus& job) {
  return {{"id", job.id},
          {"kind", job.kind},
          {"description", job.description},
          {"state", name_of(job.state)},
          {"progress", job.progress},
          {"step", job.step},
          {"result", job.result},
          {"created_unix_s", job.created_unix_s},
          {"finished_unix_s", job.finished_unix_s}};
}

Json event_json(const Event& event) {
  return {{"sequence", event.sequence},
          {"unix_time_s", event.unix_time_s},
          {"robot_time_s", event.robot_time_s},
          {"level", name_of(event.level)},
          {"source", event.source},
          {"message", event.message}};
}

Json field_json(const world::FieldStructure& field) {
  Json segments = Json::array(), circles = Json::array(), objects = Json::array();
  for (const auto& line : field.line_segments) segments.push_back({line.from.x(), line.from.y(), line.to.x(), line.to.y()});
  for (const auto& circle : field.line_circles) circles.push_back({circle.centre.x(), circle.centre.y(), circle.radius_mm});
  for (const auto& object : field.objects) {
    Json colors = Json::array();
    for (auto band = object.bands.rbegin(); band != object.bands.rend(); ++band) colors.push_back(color::name_of(band->color));
    objects.push_back({{"id", object.id}, {"x_mm", object.position.x()}, {"y_mm", object.position.y()},
                       {"radius_mm", object.radius_mm}, {"width_mm", object.width_mm}, {"depth_mm", object.depth_mm},
                       {"colors", colors}, {"landmark", object.is_landmark}});
  }
  return {{"carpet_length_mm", field.carpet_length_mm}, {"carpet_width_mm", field.carpet_width_mm},
          {"play_length_mm", field.play_length_mm},     {"play_width_mm", field.play_width_mm},
          {"line_width_mm", field.line_width_mm},       {"line_segments", segments},
          {"line_circles", circles},                    {"objects", objects}};
}

bool same_secret(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char difference = 0;
  for (std::size_t i = 0; i < a.size(); ++i) difference |= static_cast<unsigned char>(a[i] ^ b[i]);
  return difference == 0;
}

}  // namespace

struct HttpApi::Impl {
  HttpOptions options;
  ApiContext context;
  httplib::Server server;
  std::thread thread;
  int port = 0;

  Impl(const HttpOptions& opts, ApiContext ctx) : options(opts), context(ctx) {}

  bool authorised(const httplib::Request& req, httplib::Response& res) const {
    if (options.token.empty()) return true;
    const std::string expected = "Bearer " + options.token;
    if (same_secret(req.get_header_value("Authorization"), expected)) return true;
    send_error(res, 401, "unauthorized", "this call needs the header 'Authorization: Bearer <token>'");
    return false;
  }

  std::shared_ptr<const IlluminationEntry> entry_or_404(const httplib::Request& req, httplib::Response& res) const {
    const auto id = id_parameter(req.matches[1]);
    auto entry = id ? context.catalog.find(*id) : nullptr;
    if (!entry) send_error(res, 404, "not_found", "no illumination with id '" + std::string(req.matches[1]) + "'");
    return entry;
  }

  std::string in_use_id() const {
    auto snapshot = context.snapshots.latest();
    return snapshot ? snapshot->current_illumination_id : std::string();
  }

  void status(const httplib::Request&, httplib::Response& res) const {
    auto snapshot = context.snapshots.latest();
    Json body = {{"state", snapshot ? name_of(snapshot->state) : "starting"}, {"current_illumination", nullptr}};
    if (snapshot) {
      body["source"] = snapshot->source_kind;
      body["frame"] = snapshot->sequence;
      body["robot_time_s"] = snapshot->robot_time_s;
      body["frame_rate_hz"] = snapshot->frame_rate_hz;
      body["color_map_origin"] = snapshot->color_map_origin;
      body["pose_estimate"] = snapshot->pose_estimate ? estimate_json(*snapshot->pose_estimate) : Json(nullptr);
      body["true_pose"] = snapshot->true_pose ? pose_json(*snapshot->true_pose) : Json(nullptr);
      body["lighting"] = snapshot->lighting
                             ? Json{{"lux", snapshot->lighting->lux}, {"cct_k", snapshot->lighting->cct_k}}
                             : Json(nullptr);
      const auto& t = snapshot->stage_times;
      body["stage_ms"] = {{"capture", t.capture_ms},
                          {"vision_localization", t.vision_localization_ms},
                          {"illumination", t.illumination_ms}};
      body["detections"] = snapshot->detections.size();
      if (auto id = id_parameter(snapshot->current_illumination_id)) {
        if (auto entry = context.catalog.find(*id)) body["current_illumination"] = {{"id", entry->id}, {"name", entry->name}};
      }
    }
    body["speed"] = context.speed;
    body["stream_clients"] = context.stream ? context.stream->stats().clients : 0;
    body["stream_port"] = context.stream ? Json(context.stream->port()) : Json(nullptr);
    body["auth_required"] = !options.token.empty();
    body["simulated"] = context.simulation != nullptr;
    Json running = nullptr;
    for (const auto& job : context.jobs.all()) {
      if (job.state == JobState::Running) running = job_json(job);
    }
    body["job"] = running;
    send_json(res, 200, body);
  }

  // A learning session for the light of the moment, run by the loop (it drives the robot) as one job.
  void learn(const httplib::Request& req, httplib::Response& res) {
    if (!authorised(req, res)) return;
    auto body = json_object_body(req, res);
    if (!body) return;
    std::string name;
    if (body->contains("name")) {
      if (!(*body)["name"].is_string() || (*body)["name"].get<std::string>().empty() ||
          (*body)["name"].get<std::string>().size() > 200) {
        send_error(res, 400, "invalid_request", "'name' must be a string of 1 to 200 bytes");
        return;
      }
      name = (*body)["name"];
    }
    for (const auto& [key, value] : body->items()) {
      if (key != "name") {
        send_error(res, 400, "invalid_request", "unknown field '" + key + "' (learn takes only 'name')");
        return;
      }
    }
    if (!context.can_learn) {
      send_error(res, 409, "unsupported_source", "learning walks the robot; this source cannot move");
      return;
    }
    if (!name.empty() && context.catalog.find_by_name(name)) {
      send_error(res, 409, "duplicate_name", "an illumination named '" + name + "' exists");
      return;
    }
    auto ticket = std::make_shared<LearnTicket>();
    auto job = start_learn_job(context.jobs, "asked over REST", ticket);
    if (!job) {
      send_error(res, 409, "busy", "a learning job is running; wait for it (GET /api/v1/jobs)");
      return;
    }
    if (!context.commands.push(LearnIllumination{name, ticket})) {
      ticket->fail("the loop's command queue was full");
      send_error(res, 503, "busy", "the loop's command queue is full; try again");
      return;
    }
    const auto snapshot = context.snapshots.latest();
    context.events.append(EventLevel::Info, "api", "learn job " + std::to_string(job->id) + " started",
                          snapshot ? snapshot->robot_time_s : 0);
    res.set_header("Location", "/api/v1/jobs/" + std::to_string(job->id));
    send_json(res, 202, {{"job", job_json(*job)}});
  }

  void lighting(const httplib::Request& req, httplib::Response& res) {
    if (!authorised(req, res)) return;
    auto body = json_object_body(req, res);
    if (!body) return;
    if (!context.simulation) {
      send_error(res, 409, "unsupported_source", "lighting control needs the simulated source");
      return;
    }
    const auto lux = number_field(*body, "lux", 10, 100000, res);
    if (!lux) return;
    const auto cct = number_field(*body, "cct", scenario::kMinCctK, scenario::kMaxCctK, res);
    if (!cct) return;
    ChangeLighting command{{*lux, *cct}, LightingChange::Step, 0};
    if (body->contains("mode")) {
      const Json& mode = (*body)["mode"];
      if (!mode.is_string() || (mode != "step" && mode != "ramp")) {
        send_error(res, 400, "invalid_request", "'mode' must be \"step\" or \"ramp\"");
        return;
      }
      if (mode == "ramp") {
        const auto duration = number_field(*body, "duration_s", 0.1, 3600, res);
        if (!duration) return;
        command.change = LightingChange::Ramp;
        command.duration_s = *duration;
      }
    }
    if (!context.commands.push(command)) {
      send_error(res, 503, "busy", "the loop's command queue is full; try again");
      return;
    }
    send_json(res, 202, {{"lux", *lux}, {"cct", *cct}, {"mode", command.change == LightingChange::Ramp ? "ramp" : "step"},
                         {"duration_s", command.duration_s}});
  }

  // A person switches the loop to a stored illumination's map by hand; the loop logs it when it applies it.
  void use(const httplib::Request& req, httplib::Response& res) {
    if (!authorised(req, res)) return;
    auto entry = entry_or_404(req, res);
    if (!entry) return;
    const Json body = {{"illumination", {{"id", entry->id}, {"name", entry->name}}}};
    if (!context.commands.push(UseIllumination{std::move(entry), "chosen by hand over REST"})) {
      send_error(res, 503, "busy", "the loop's command queue is full; try again");
      return;
    }
    send_json(res, 202, body);
  }

  void import_document(const httplib::Request& req, httplib::Response& res) {
    if (!authorised(req, res)) return;
    try {
      Json imported = Json::array();
      for (const auto& entry : context.catalog.import_document(req.body)) imported.push_back(illumination_json(*entry, false));
      context.events.append(EventLevel::Info, "api", "imported " + std::to_string(imported.size()) + " illumination(s)");
      send_json(res, 201, {{"imported", imported}});
    } catch (const NoStoreAttached& error) {
      send_error(res, 503, "no_store", error.what());
    } catch (const DuplicateIlluminationName& error) {
      send_error(res, 409, "duplicate_name", error.what());
    } catch (const std::invalid_argument& error) {
      send_error(res, 400, "invalid_document", error.what());
    } catch (const std::runtime_error& error) {
      send_error(res, 400, "invalid_document", error.what());
    }
  }

  void export_document(std::optional<IlluminationId> id, httplib::Response& res) const {
    try {
      const std::string document = context.catalog.export_document(id);
      res.status = 200;
      res.set_header("Content-Disposition", std::string("attachment; filename=\"illumination-") +
                                                (id ? std::to_string(*id) : std::string("all")) + ".json\"");
      res.set_content(document, "application/json");
    } catch (const NoStoreAttached& error) {
      send_error(res, 503, "no_store", error.what());
    } catch (const std::out_of_range& error) {
      send_error(res, 404, "not_found", error.what());
    }
  }

  void remove(const httplib::Request& req, httplib::Response& res) {
    if (!authorised(req, res)) return;
    auto entry = entry_or_404(req, res);
    if (!entry) return;
    if (std::to_string(entry->id) == in_use_id()) {
      send_error(res, 409, "in_use", "illumination " + std::to_string(entry->id) + " is in use; it cannot be deleted");
      return;
    }
    context.catalog.remove(entry->id);
    context.events.append(EventLevel::Info, "api", "deleted illumination '" + entry->name + "'");
    res.status = 204;
  }

  void colormap_slice(const httplib::Request& req, httplib::Response& res) const {
    auto snapshot = context.snapshots.latest();
    if (!snapshot || !snapshot->color_map) {
      send_error(res, 404, "no_color_map", "no color map is in use yet");
      return;
    }
    const auto axis = parse_slice_axis(req.get_param_value("axis"));
    if (!axis) {
      send_error(res, 400, "invalid_request", "'axis' must be y, cb or cr");
      return;
    }
    const int cells = 1 << snapshot->color_map->bits_per_channel();
    const auto index = id_parameter(req.get_param_value("index"));
    if (!index || *index >= cells) {
      send_error(res, 400, "invalid_request", "'index' must be a cell index in [0, " + std::to_string(cells - 1) + "]");
      return;
    }
    res.status = 200;
    res.set_content(colormap_slice_png(*snapshot->color_map, *axis, static_cast<int>(*index)), "image/png");
  }

  void events(const httplib::Request& req, httplib::Response& res) const {
    std::uint64_t since = 0;
    if (req.has_param("since")) {
      const auto parsed = id_parameter(req.get_param_value("since"));
      if (!parsed) {
        send_error(res, 400, "invalid_request", "'since' must be a non-negative integer (an event's sequence)");
        return;
      }
      since = static_cast<std::uint64_t>(*parsed);
    }
    Json list = Json::array();
    for (const auto& event : context.events.since(since, 1000)) list.push_back(event_json(event));
    send_json(res, 200, {{"events", list}, {"last_sequence", context.events.last_sequence()}});
  }

  void routes() {
    server.set_payload_max_length(options.max_body_bytes);
    server.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
      if (!res.body.empty()) return;
      if (res.status == 413) {
        send_error(res, 413, "payload_too_large", "the request body exceeds the limit");
      } else if (res.status == 404) {
        send_error(res, 404, "not_found", "no such resource: " + req.method + " " + req.path);
      } else {
        send_error(res, res.status, "http_error", "request failed with status " + std::to_string(res.status));
      }
    });
    server.set_exception_handler([this](const httplib::Request& req, httplib::Response& res, std::exception_ptr error) {
      std::string what = "unknown error";
      try {
        std::rethrow_exception(error);
      } catch (const std::exception& e) {
        what = e.what();
      } catch (...) {
      }
      context.events.append(EventLevel::Error, "api", req.method + " " + req.path + " failed: " + what);
      send_error(res, 500, "internal", what);
    });
    server.set_logger([this](const httplib::Request&, const httplib::Response& res) {
      context.metrics.count_http_response(res.status);
    });

    const std::string v1 = "/api/v1";
    server.Get(v1 + "/status", [this](const auto& req, auto& res) { status(req, res); });
    server.Get(v1 + "/illuminations", [this](const httplib::Request&, httplib::Response& res) {
      const std::string in_use = in_use_id();
      Json list = Json::array();
      for (const auto& entry : context.catalog.entries()) {
        list.push_back(illumination_json(*entry, std::to_string(entry->id) == in_use));
      }
      send_json(res, 200, {{"illuminations", list}});
    });
    server.Get(v1 + "/illuminations/export", [this](const httplib::Request&, httplib::Response& res) {
      export_document(std::nullopt, res);
    });
    server.Get(v1 + R"(/illuminations/([^/]+))", [this](const httplib::Request& req, httplib::Response& res) {
      if (auto entry = entry_or_404(req, res)) send_json(res, 200, illumination_json(*entry, std::to_string(entry->id) == in_use_id()));
    });
    server.Get(v1 + R"(/illuminations/([^/]+)/export)", [this](const httplib::Request& req, httplib::Response& res) {
      if (auto entry = entry_or_404(req, res)) export_document(entry->id, res);
    });
    server.Post(v1 + "/illuminations/import", [this](const auto& req, auto& res) { import_document(req, res); });
    server.Post(v1 + R"(/illuminations/([^/]+)/use)", [this](const auto& req, auto& res) { use(req, res); });
    server.Delete(v1 + R"(/illuminations/([^/]+))", [this](const auto& req, auto& res) { remove(req, res); });
    server.Post(v1 + "/learn", [this](const auto& req, auto& res) { learn(req, res); });
    server.Get(v1 + "/jobs", [this](const httplib::Request&, httplib::Response& res) {
      Json list = Json::array();
      for (const auto& job : context.jobs.all()) list.push_back(job_json(job));
      send_json(res, 200, {{"jobs", list}});
    });
    server.Get(v1 + R"(/jobs/([^/]+))", [this](const httplib::Request& req, httplib::Response& res) {
      const auto id = id_parameter(req.matches[1]);
      const auto job = id ? context.jobs.find(static_cast<std::uint64_t>(*id)) : std::nullopt;
      if (!job) {
        send_error(res, 404, "not_found", "no job with id '" + std::string(req.matches[1]) + "'");
        return;
      }
      send_json(res, 200, job_json(*job));
    });
    server.Get(v1 + "/field", [this](const httplib::Request&, httplib::Response& res) {
      if (!context.field) {
        send_error(res, 404, "no_field", "this source has no known field structure");
        return;
      }
      send_json(res, 200, field_json(*context.field));
    });
    server.Get(v1 + "/colormap/slice", [this](const auto& req, auto& res) { colormap_slice(req, res); });
    server.Get(v1 + "/events", [this](const auto& req, auto& res) { events(req, res); });
    server.Post(v1 + "/lighting", [this](const auto& req, auto& res) { lighting(req, res); });
    server.Get("/metrics", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(context.metrics.render(context.stream ? context.stream->stats() : StreamStats{}),
                      "text/plain; version=0.0.4");
    });

    // Static files: httplib refuses paths with ".." segments, so nothing outside these folders is served.
    server.set_mount_point("/vendor/uplot", (options.web_root / "node_modules" / "uplot" / "dist").string());
    if (!server.set_mount_point("/", (options.web_root / "public").string())) {
      throw std::runtime_error("the dashboard's folder " + (options.web_root / "public").string() + " does not exist");
    }
    server.set_file_request_handler([](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-cache");
    });
  }
};

HttpApi::HttpApi(const HttpOptions& options, ApiContext context) : impl_(std::make_unique<Impl>(options, context)) {
  impl_->routes();
  auto& server = impl_->server;
  // cpp-httplib holds a pool thread for each keep-alive connection until it closes. Its defaults (8 threads,
  // 5 requests per connection, 5 s idle timeout) made a client with more connections wait up to seconds for a
  // thread (p99 1.1 s at 200 requests/s); idle threads are cheap, so: many of them, long-lived connections, and
  // a short idle timeout that hands a thread back soon.
  constexpr std::size_t kHttpThreads = 32;
  server.new_task_queue = [] { return new httplib::ThreadPool(kHttpThreads); };
  server.set_keep_alive_max_count(1000);
  server.set_keep_alive_timeout(1);
  impl_->port = options.port == 0 ? server.bind_to_any_port(options.address)
                                  : (server.bind_to_port(options.address, options.port) ? options.port : -1);
  if (impl_->port <= 0) {
    throw std::runtime_error("http: cannot listen on " + options.address + ":" + std::to_string(options.port) +
                             " (address in use or not available)");
  }
  impl_->thread = std::thread([this] { impl_->server.listen_after_bind(); });
  // stop() is a no-op until the server runs; wait so that an early stop cannot leave listen() blocked.
  while (!server.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

HttpApi::~HttpApi() { stop(); }

std::uint16_t HttpApi::port() const { return static_cast<std::uint16_t>(impl_->port); }

void HttpApi::stop() {
  if (!impl_->thread.joinable()) return;
  impl_->server.stop();
  impl_->thread.join();
}

}  // namespace autocolor::daemon
