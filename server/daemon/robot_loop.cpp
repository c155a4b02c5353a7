#include "server/daemon/robot_loop.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <numbers>

#include "core/agent/localizing_robot.hpp"
#include "core/illumination/illumination_decision.hpp"
#include "core/illumination/rg_histogram.hpp"
#include "core/vision/pipeline.hpp"

namespace autocolor::daemon {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string format(const char* pattern, auto... values) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, values...);
  return buffer;
}

// Holds the loop to robot time / speed in wall time. After a stall (a slow frame, a debugger) it starts
// counting afresh instead of racing to catch up.
class Pacer {
 public:
  explicit Pacer(double speed) : speed_(speed) {}

  void wait_for(double robot_time_s, const std::atomic<bool>& stop) {
    const auto now = Clock::now();
    if (!started_) {
      start_wall_ = now;
      start_robot_ = robot_time_s;
      started_ = true;
      return;
    }
    auto target = start_wall_ + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>((robot_time_s - start_robot_) / speed_));
    if (now > target + std::chrono::milliseconds(500)) {
      start_wall_ = now;
      start_robot_ = robot_time_s;
      return;
    }
    while (!stop.load() && Clock::now() < target) {
      std::this_thread::sleep_until(std::min(target, Clock::now() + std::chrono::milliseconds(50)));
    }
  }

 private:
  double speed_;
  bool started_ = false;
  Clock::time_point start_wall_;
  double start_robot_ = 0;
};

// Frames per wall second over the last second.
class RateMeter {
 public:
  double tick(Clock::time_point now) {
    times_.push_back(now);
    while (!times_.empty() && seconds_between(times_.front(), now) > 1.0) times_.pop_front();
    if (times_.size() < 2) return 0;
    return static_cast<double>(times_.size() - 1) / seconds_between(times_.front(), now);
  }

 private:
  std::deque<Clock::time_point> times_;
};

// Keeps a mobile robot looking around until the planner (Algorithm 2) drives it: a 0.5 m square walk and a
// head sweep, so the camera sees every side of the field.
class Wander {
 public:
  void step(agent::Robot& robot, double robot_time_s) {
    robot.set_head({0.7 * std::sin(2 * std::numbers::pi * robot_time_s / 8.0), -0.15});
    if (robot.is_walking()) return;
    robot.walk(agent::WalkCommand::relative(leg_ % 2 == 0 ? world::Pose2D{500, 0, 0}
                                                           : world::Pose2D{0, 0, std::numbers::pi / 2}));
    ++leg_;
  }

 private:
  int leg_ = 0;
};

// The loop's robot seen through a stopwatch on next_frame(), so that the capture's share of a localizing step
// is known.
class CaptureTimedRobot final : public agent::Robot {
 public:
  explicit CaptureTimedRobot(agent::Robot& robot) : robot_(robot) {}

  agent::RobotDescription describe() const override { return robot_.describe(); }
  double now() const override { return robot_.now(); }
  std::optional<agent::CameraFrame> next_frame() override {
    const auto start = Clock::now();
    auto frame = robot_.next_frame();
    last_capture_s_ = seconds_between(start, Clock::now());
    return frame;
  }
  world::Pose2D take_odometry() override { return robot_.take_odometry(); }
  void walk(const agent::WalkCommand& command) override { robot_.walk(command); }
  void stop_walking() override { robot_.stop_walking(); }
  bool is_walking() const override { return robot_.is_walking(); }
  void set_head(const world::HeadAngles& head) override { robot_.set_head(head); }

  double last_capture_s() const { return last_capture_s_; }

 private:
  agent::Robot& robot_;
  double last_capture_s_ = 0;
};

void copy_detections(const vision::FrameObjects& objects, const world::FieldStructure& field,
                     std::vector<Detection>& out) {
  out.reserve(objects.detections.size());
  for (const auto& detection : objects.detections) {
    const auto& object = field.objects[static_cast<std::size_t>(detection.object_index)];
    const color::FieldColor color = detection.band_count > 0 ? detection.bands[0].color : object.bands.front().color;
    out.push_back({object.id, std::string(color::name_of(color)), detection.box});
  }
}

// An even subsample of at most `limit` particles, so the stream's message size does not grow with the filter.
void copy_particles(const localization::ParticleFilter& filter, std::size_t limit, std::vector<Particle>& out) {
  const std::size_t stride = std::max<std::size_t>(1, (filter.size() + limit - 1) / std::max<std::size_t>(limit, 1));
  out.reserve(filter.size() / stride + 1);
  for (std::size_t i = 0; i < filter.size(); i += stride) out.push_back({filter.particle(i), filter.weight(i)});
}

std::size_t index_of(const std::vector<std::shared_ptr<const IlluminationEntry>>& entries, IlluminationId id) {
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i]->id == id) return i;
  }
  return entries.size();
}

}  // namespace

const char* name_of(LoopState state) {
  switch (state) {
    case LoopState::Starting: return "starting";
    case LoopState::Running: return "running";
    case LoopState::Ended: return "ended";
    case LoopState::Stopped: return "stopped";
  }
  return "stopped";
}

RobotLoop::RobotLoop(agent::Robot& robot, SimulationAccess* simulation, LoopWorld world, const LoopOptions& options,
                     LoopChannels channels)
    : robot_(robot), simulation_(simulation), world_(std::move(world)), options_(options), channels_(channels) {}

RobotLoop::~RobotLoop() { stop(); }

void RobotLoop::use(std::shared_ptr<const IlluminationEntry> illumination) { initial_ = std::move(illumination); }

void RobotLoop::start() {
  thread_ = std::thread([this] { run(); });
}

void RobotLoop::stop() {
  stop_requested_ = true;
  if (thread_.joinable()) thread_.join();
}

void RobotLoop::run() {
  const agent::RobotDescription description = robot_.describe();
  const bool paced = description.kind != "camera";  // a camera paces itself; simulation and replay do not
  Pacer pacer(paced ? options_.speed : 1.0);
  RateMeter rate;
  Wander wander;
  std::shared_ptr<const IlluminationEntry> current = initial_;
  double next_test_time = -1;
  std::optional<IlluminationTest> last_test;
  bool reported_unknown_light = false;
  std::uint64_t sequence = 0;
  CaptureTimedRobot timed_robot(robot_);
  agent::LocalizingRobot localizer(timed_robot, world_.field);
  std::mt19937_64 filter_rng(options_.seed);
  if (world_.start_pose) {
    localizer.start_at(*world_.start_pose, filter_rng);
  } else {
    localizer.start_lost(filter_rng);
  }
  auto log = [this](EventLevel level, const std::string& message, double robot_time) {
    channels_.events.append(level, "loop", message, robot_time);
  };

  auto apply = [&](Command& command, double robot_time) {
    if (auto* lighting = std::get_if<ChangeLighting>(&command)) {
      if (!simulation_) return;
      simulation_->change_lighting(lighting->target, lighting->change, lighting->duration_s);
      log(EventLevel::Info,
          format("lighting → %.0f lux, %.0f K (%s over %.1f s)", lighting->target.lux, lighting->target.cct_k,
                 lighting->change == LightingChange::Step ? "step" : "ramp", lighting->duration_s),
          robot_time);
    } else if (auto* use = std::get_if<UseIllumination>(&command)) {
      current = use->illumination;
      reported_unknown_light = false;
      log(EventLevel::Info, "using illumination '" + current->name + "': " + use->reason, robot_time);
    }
  };

  log(EventLevel::Info, "loop started on the " + description.kind + " source", robot_.now());
  while (!stop_requested_) {
    while (auto command = channels_.commands.pop()) apply(*command, robot_.now());

    // A map whose labels are not the field colors (an imported one) still segments the frame for the dashboard,
    // but the vision pipeline cannot recognise objects with it: the filter then runs on odometry alone.
    const color::ColorMap* map = current ? current->color_map.get() : nullptr;
    const bool map_sees_objects = map && vision::labels_follow_field_colors(*map);
    const auto step_start = Clock::now();
    const agent::LocalizedFrame* step = localizer.step(map_sees_objects ? map : nullptr, filter_rng);
    if (!step) {
      // The last frame's snapshot stays what readers see, marked ended.
      const auto previous = channels_.snapshots.latest();
      if (!previous || previous->state != LoopState::Ended) {
        auto ended = previous ? std::make_shared<Snapshot>(*previous) : std::make_shared<Snapshot>();
        ended->state = LoopState::Ended;
        ended->source_kind = description.kind;
        ended->frame_rate_hz = 0;
        ended->pose_estimate = localizer.estimate();
        log(EventLevel::Info, "the source has no more frames", robot_.now());
        channels_.snapshots.publish(std::move(ended));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    const auto step_end = Clock::now();
    const agent::CameraFrame& frame = step->frame;

    auto snapshot = std::make_shared<Snapshot>();
    snapshot->sequence = ++sequence;
    snapshot->robot_time_s = frame.time_s;
    snapshot->state = LoopState::Running;
    snapshot->source_kind = description.kind;
    snapshot->frame = frame.image.clone();
    snapshot->stage_times.capture_ms = 1e3 * timed_robot.last_capture_s();
    snapshot->stage_times.vision_localization_ms =
        1e3 * seconds_between(step_start, step_end) - snapshot->stage_times.capture_ms;

    if (current) {
      snapshot->color_map = current->color_map;
      snapshot->color_map_origin = current->origin;
      snapshot->current_illumination_id = std::to_string(current->id);
      if (map_sees_objects) {
        snapshot->labels = localizer.vision().labels().clone();
      } else {
        snapshot->labels = color::LabelImage(snapshot->frame.size());
        current->color_map->apply(snapshot->frame, snapshot->labels);
      }
    } else {
      snapshot->color_map_origin = "no color map yet";
    }
    if (step->objects) copy_detections(*step->objects, localizer.structure(), snapshot->detections);
    snapshot->pose_estimate = step->estimate;
    copy_particles(localizer.filter(), options_.max_streamed_particles, snapshot->particles);

    const auto illumination_start = Clock::now();
    if (frame.time_s >= next_test_time && current) {
      next_test_time = frame.time_s + options_.illumination_test_period_s;
      const auto entries = channels_.catalog.entries();
      const std::size_t current_index = index_of(entries, current->id);
      if (current_index < entries.size()) {
        const illumination::RgPdf test = illumination::rg_histogram(frame.image).pdf();
        std::vector<illumination::RangeTest> tests;
        IlluminationTest report{frame.time_s, {}, std::to_string(current->id)};
        for (const auto& entry : entries) {
          tests.push_back(entry->statistics->test(test));
          report.distances.push_back({std::to_string(entry->id), tests.back().average_distance,
                                      entry->statistics->average_distances().mean, tests.back().upper_bound,
                                      tests.back().within_range});
        }
        const auto decision = illumination::decide_illumination(std::move(tests), current_index, std::nullopt);
        switch (decision.action) {
          case illumination::IlluminationAction::kStay:
          case illumination::IlluminationAction::kStayWithTracked:
            channels_.metrics.count_decision(Decision::Stay);
            reported_unknown_light = false;
            break;
          case illumination::IlluminationAction::kSwitch:
            channels_.metrics.count_decision(Decision::Switch);
            current = entries[decision.illumination];
            reported_unknown_light = false;
            log(EventLevel::Info,
                format("switched to illumination '%s' (dAvg %.4f within its bound %.4f)", current->name.c_str(),
                       decision.known[decision.illumination].average_distance,
                       decision.known[decision.illumination].upper_bound),
                frame.time_s);
            break;
          case illumination::IlluminationAction::kNewIllumination:
            channels_.metrics.count_decision(Decision::NewIllumination);
            if (!reported_unknown_light) {
              reported_unknown_light = true;
              log(EventLevel::Warning,
                  format("the light matches no known illumination (dAvg %.4f > bound %.4f of the current one); "
                         "autonomous learning is not wired in yet: POST /api/v1/learn relearns from simulator labels",
                         decision.known[current_index].average_distance, decision.known[current_index].upper_bound),
                  frame.time_s);
            }
            break;
        }
        report.current_illumination_id = std::to_string(current->id);
        last_test = std::move(report);
      }
    }
    snapshot->illumination_test = last_test;
    const auto publish_start = Clock::now();
    snapshot->stage_times.illumination_ms = 1e3 * seconds_between(illumination_start, publish_start);

    if (simulation_) {
      snapshot->true_pose = simulation_->true_pose();
      snapshot->lighting = simulation_->lighting();
    }
    snapshot->frame_rate_hz = rate.tick(publish_start);
    snapshot->unix_time_s = unix_now();
    channels_.metrics.count_frame();
    channels_.metrics.set_loop_rate(snapshot->frame_rate_hz);
    channels_.metrics.add_stage_time(Stage::Capture, snapshot->stage_times.capture_ms / 1e3);
    channels_.metrics.add_stage_time(Stage::VisionLocalization, snapshot->stage_times.vision_localization_ms / 1e3);
    channels_.metrics.add_stage_time(Stage::Illumination, snapshot->stage_times.illumination_ms / 1e3);
    channels_.snapshots.publish(std::move(snapshot));

    if (options_.wander && description.can_move) wander.step(robot_, frame.time_s);
    if (paced) pacer.wait_for(frame.time_s, stop_requested_);
  }
  if (description.can_move) robot_.stop_walking();
  log(EventLevel::Info, "loop stopped", robot_.now());
}

}  // namespace autocolor::daemon
