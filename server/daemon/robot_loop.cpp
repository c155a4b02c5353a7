#include "server/daemon/robot_loop.hpp"

#include <cstdio>
#include <ctime>
#include <deque>
#include <map>
#include <set>
#include <stdexcept>

#include "core/agent/corrected_robot.hpp"
#include "core/agent/light_doubt_guard.hpp"
#include "core/agent/localizing_robot.hpp"
#include "core/color/lens_calibration.hpp"
#include "core/learning/camera_calibration.hpp"
#include "core/vision/pipeline.hpp"
#include "server/daemon/learn_job.hpp"
#include "server/daemon/loop_support.hpp"
#include "server/daemon/session_learner.hpp"

namespace autocolor::daemon {
namespace {

std::string format(const char* pattern, auto... values) {
  char buffer[320];
  std::snprintf(buffer, sizeof buffer, pattern, values...);
  return buffer;
}

std::string utc_stamp(double unix_s) {
  const std::time_t seconds = static_cast<std::time_t>(unix_s);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &utc);
  return text;
}

// The store's kind of an adaptation event.
std::string source_of(agent::AdaptationEventKind kind) {
  return std::string("illumination.") + agent::adaptation_event_name(kind);
}

Decision decision_of(illumination::IlluminationAction action) {
  switch (action) {
    case illumination::IlluminationAction::kStay:
    case illumination::IlluminationAction::kStayWithTracked: return Decision::Stay;
    case illumination::IlluminationAction::kSwitch: return Decision::Switch;
    case illumination::IlluminationAction::kNewIllumination: return Decision::NewIllumination;
  }
  return Decision::Stay;
}

// A stored illumination the adapter knows: a root (one that revises no stored one) and what stands in for it,
// its newest minor revision if it has one.
struct StoredKnowledge {
  std::shared_ptr<const IlluminationEntry> root, effective;
};

std::vector<StoredKnowledge> stored_knowledge(const std::vector<std::shared_ptr<const IlluminationEntry>>& entries) {
  std::set<IlluminationId> ids;
  for (const auto& entry : entries) ids.insert(entry->id);
  std::vector<StoredKnowledge> knowledge;
  std::map<IlluminationId, std::size_t> index_of_root;
  for (const auto& entry : entries) {
    if (entry->revision_of && ids.count(*entry->revision_of)) continue;
    index_of_root[entry->id] = knowledge.size();
    knowledge.push_back({entry, entry});
  }
  for (const auto& entry : entries) {  // by id: the newest revision is the last
    if (!entry->revision_of) continue;
    const auto root = index_of_root.find(*entry->revision_of);
    if (root != index_of_root.end() && entry->id != root->first) knowledge[root->second].effective = entry;
  }
  return knowledge;
}

IlluminationEntry entry_from(const agent::KnownIllumination& known, const std::string& learned_how,
                             const std::string& origin, double robot_time_s) {
  IlluminationEntry entry;
  entry.name = known.name;
  entry.created_unix_s = unix_now();
  entry.created_robot_s = robot_time_s;
  entry.learned_how = learned_how;
  entry.origin = origin;
  entry.statistics = std::make_shared<const illumination::IlluminationModel>(known.statistics);
  entry.color_map = std::make_shared<const color::ColorMap>(known.map);
  return entry;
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

std::string LoopOptions::validation_error() const {
  if (!(speed > 0 && speed <= 100)) return "speed must lie in (0, 100]";
  if (!(revision_period_s > 0)) return "revision_period_s must be > 0";
  if (!(min_adapter_session_interval_s >= 0)) return "min_adapter_session_interval_s must be >= 0";
  if (const std::string error = adapter.validation_error(); !error.empty()) return "adapter: " + error;
  if (const std::string error = session.validation_error(); !error.empty()) return "learning session: " + error;
  return {};
}

// The loop thread's state and work: one frame at a time, and a learning session's frames inside it.
class RobotLoop::Run final : public LearningObserver {
 public:
  explicit Run(RobotLoop& loop)
      : loop_(loop),
        channels_(loop.channels_),
        description_(loop.robot_.describe()),
        paced_(description_.kind != "camera"),  // a camera paces itself; simulation and replay do not
        pacer_(paced_ ? loop.options_.speed : 1.0),
        timed_robot_(loop.robot_),
        camera_(timed_robot_),
        localizer_(camera_, loop.world_.field, loop.options_.localizer),
        rng_(loop.options_.seed),
        learner_(localizer_, loop.planner_, loop.options_.session, loop.options_.min_adapter_session_interval_s, rng_, *this) {
    if (loop.world_.start_pose) {
      localizer_.start_at(*loop.world_.start_pose, rng_);
      learner_.set_known_start(loop.world_.start_pose);
    } else {
      localizer_.start_lost(rng_);
    }
  }

  void run() {
    log(EventLevel::Info, "loop", "loop started on the " + description_.kind + " source");
    calibrate_camera();
    rebuild_from_catalog(loop_.preferred_);
    while (!loop_.stop_requested_) frame();
    finish();
  }

  // The lens correction: the stored calibration, updated by a measurement at the start pose unless it is
  // complete (or the robot cannot measure), and stored again when that changed it.
  void calibrate_camera() {
    if (!loop_.options_.calibrate_camera) return;
    const learning::CameraCalibrationOptions options;
    const std::optional<color::LensCalibration> stored = load_lens();
    std::optional<color::LensCalibration> measured;
    if (loop_.world_.start_pose && description_.can_move && !(stored && stored->complete())) {
      const learning::CameraCalibration calibration =
          learning::calibrate_camera(camera_, loop_.world_.field, *loop_.world_.start_pose, options);
      if (calibration.estimate.ok) {
        measured = color::lens_calibration_of(calibration.estimate);
        log(EventLevel::Info, "camera", "vignetting calibrated at the start pose: " + calibration.estimate.message);
      } else {
        log(EventLevel::Warning, "camera",
            std::string("vignetting not calibrated at the start pose") + (stored ? "" : ", frames stay raw") + ": " +
                calibration.estimate.message);
      }
      localizer_.start_at(*loop_.world_.start_pose, rng_);  // the calibration's frames did not go through it
    }
    const std::optional<color::LensCalibration> lens = color::update_lens_calibration(stored, measured);
    if (!lens) return;  // nothing stored, nothing measured: raw frames (a source that cannot move, or said why)
    camera_.set_correction(color::VignettingCorrection(lens->vignetting, color::CameraResponseModel(options.response),
                                                       {description_.intrinsics.width, description_.intrinsics.height}));
    const std::string text = "lens correction in use: " + color::describe(*lens);
    if (!stored) {
      log(EventLevel::Info, "camera", text);
    } else if (*lens == *stored) {
      log(EventLevel::Info, "camera", text + " (stored)");
    } else {
      log(EventLevel::Info, "camera", text + " (stored, a channel measured now)");
    }
    if (lens != stored) save_lens(*lens);
  }

  std::optional<color::LensCalibration> load_lens() {
    if (!channels_.lens) return std::nullopt;
    try {
      return channels_.lens->load_lens(description_.kind);
    } catch (const std::runtime_error& error) {
      log(EventLevel::Warning, "camera", std::string("the stored lens calibration could not be read: ") + error.what());
      return std::nullopt;
    }
  }

  void save_lens(const color::LensCalibration& lens) {
    if (!channels_.lens) return;
    try {
      channels_.lens->save_lens(description_.kind, lens);
    } catch (const std::runtime_error& error) {
      log(EventLevel::Warning, "camera", std::string("the lens calibration could not be stored: ") + error.what());
    }
  }

  // LearningObserver: the session's frames.
  std::string name_for_new_illumination(std::size_t) override {
    if (!ticket_) {
      ticket_ = std::make_shared<LearnTicket>();
      start_learn_job(channels_.jobs, "the light matches no known illumination", ticket_);
    }
    return "learned " + utc_stamp(unix_now()) + " UTC";
  }

  // Draws the plan's path from `from` on the field map; returns its steps as text.
  std::string show_path(const LearningPlan& plan, const world::Pose2D& from) {
    planned_path_ = {from};
    std::string steps;
    for (const learning::LearningStep& step : plan.steps) {
      planned_path_.push_back(step.target);
      steps += format(" %s at (%.0f, %.0f, %.0f°);", std::string(color::name_of(step.color)).c_str(), step.target.x,
                      step.target.y, world::rad_to_deg(step.target.theta));
    }
    return steps;
  }

  void on_plan(const LearningPlan& plan, const learning::SessionStart& start, std::size_t total_steps) override {
    const std::string steps = show_path(plan, start.pose);
    ++sessions_;
    learning_steps_done_ = 0;
    learning_origin_ = "learning its colors (" + plan.method + ")";
    const bool known = start.known_exactly();
    const std::string where =
        format("(%.0f, %.0f, %.0f°)", start.pose.x, start.pose.y, world::rad_to_deg(start.pose.theta)) +
        (known ? "" : format(", sd %.0f mm, %.1f°", start.uncertainty.position_mm,
                             world::rad_to_deg(start.uncertainty.heading_rad)));
    const std::string message = "plan by the " + plan.method + ": green and white by scanning at the " +
                                (known ? "known start " : "believed ") + where + ", then" + steps;
    log(EventLevel::Info, "learning.plan", message);
    if (ticket_) ticket_->report(0.5 / static_cast<double>(total_steps), "planned: " + plan.method);
  }

  void on_replan(const LearningPlan& plan, const world::Pose2D& from) override {
    const std::string steps = show_path(plan, from);
    log(EventLevel::Info, "learning.replan",
        format("a step failed: planned again by the %s from (%.0f, %.0f, %.0f°):", plan.method.c_str(), from.x, from.y,
               world::rad_to_deg(from.theta)) +
            steps);
  }

  bool on_frame(const agent::CameraFrame& frame, const color::ColorMap* known,
                const learning::KnownColorTracker& session) override {
    apply_commands(true);
    if (known && (learning_map_dirty_ || !published_map_)) {
      published_map_ = std::make_shared<const color::ColorMap>(*known);
      learning_map_dirty_ = false;
    }
    auto snapshot = frame_snapshot(frame, known ? &session.vision().labels() : nullptr,
                                   known ? &session.vision().objects() : nullptr, session.estimate(), session.filter());
    snapshot->color_map = known ? published_map_ : nullptr;
    snapshot->color_map_origin = learning_origin_ + format(": %zu steps done", learning_steps_done_);
    snapshot->current_illumination_id.clear();
    snapshot->stage_times.capture_ms = 1e3 * timed_robot_.last_capture_s();
    publish(std::move(snapshot));
    if (paced_) pacer_.wait_for(frame.time_s, loop_.stop_requested_);
    return !loop_.stop_requested_;
  }

  void on_look_frame(const agent::CameraFrame& frame) override {
    apply_commands(true);
    ++look_frames_;
    auto snapshot = frame_snapshot(frame, nullptr, nullptr, localizer_.estimate(), localizer_.filter());
    snapshot->color_map = published_map_;
    snapshot->color_map_origin = map_origin();
    snapshot->stage_times.capture_ms = 1e3 * timed_robot_.last_capture_s();
    publish(std::move(snapshot));
    if (paced_) pacer_.wait_for(frame.time_s, loop_.stop_requested_);
  }

  void on_step(const learning::StepOutcome& outcome, std::size_t total_steps) override {
    ++learning_steps_done_;
    learning_map_dirty_ = learning_map_dirty_ || outcome.learned;
    const std::string color(color::name_of(outcome.color));
    const std::string where = outcome.scanned ? std::string("by scanning in place")
                                              : format("at (%.0f, %.0f)", outcome.believed_pose.x, outcome.believed_pose.y);
    const std::string message =
        outcome.learned
            ? format("step %zu of %zu: %s learned %s (%zu pixels, %s model, %d of %d frames accepted)",
                     learning_steps_done_, total_steps, color.c_str(), where.c_str(), outcome.samples,
                     outcome.model.c_str(), outcome.frames_accepted, outcome.frames_looked)
            : format("step %zu of %zu: %s not learned %s: %s", learning_steps_done_, total_steps, color.c_str(),
                     where.c_str(), outcome.message.c_str());
    log(outcome.learned ? EventLevel::Info : EventLevel::Warning, "learning.step", message, outcome.finished_s);
    if (ticket_)
      ticket_->report(0.95 * static_cast<double>(learning_steps_done_) / static_cast<double>(total_steps), message);
  }

 private:
  // What the adapter knows, by its index: the stored illumination (its id once stored) each stands for.
  struct Slot {
    std::optional<IlluminationId> root;  // nothing while its first write is in flight
    std::uint64_t write_token = 0;
    std::string name, origin;
  };
  // The map in use after minor updates, waiting to be stored as the illumination's newest revision.
  struct PendingRevision {
    std::size_t slot = 0;
    color::ColorMap map;
    illumination::IlluminationModel statistics;
    double time_s = 0;
  };

  void log(EventLevel level, const std::string& source, const std::string& message, double robot_time_s = -1) {
    channels_.events.append(level, source, message, robot_time_s < 0 ? loop_.robot_.now() : robot_time_s);
  }

  void frame() {
    apply_commands(false);
    take_write_results();

    const color::ColorMap* map = adapter_ ? &adapter_->map() : nullptr;
    const auto step_start = Clock::now();
    const agent::LocalizedFrame* step = localizer_.step(map, rng_);
    if (!step) {
      source_ended();
      return;
    }
    const auto step_end = Clock::now();
    const agent::CameraFrame frame = step->frame;  // shares the pixels; the step's buffers change if a session runs
    auto snapshot = frame_snapshot(frame, map ? &localizer_.vision().labels() : nullptr, step->objects,
                                   localizer_.estimate(), localizer_.filter());
    snapshot->stage_times.capture_ms = 1e3 * timed_robot_.last_capture_s();
    snapshot->stage_times.vision_localization_ms =
        1e3 * seconds_between(step_start, step_end) - snapshot->stage_times.capture_ms;

    const auto illumination_start = Clock::now();
    const std::size_t sessions_before = sessions_, look_frames_before = look_frames_;
    if (adapter_) {
      // Algorithm 1 after the frame; its new-illumination branch runs a learning session in here.
      const agent::AdaptationStep adapted =
          adapter_->observe(frame.image, localizer_.vision().labels(), *step->objects, frame.time_s);
      light_doubt_.after_observe(adapted, localizer_, rng_);
      handle_adaptation(adapted, frame.time_s);
    }
    store_revision_when_due(frame.time_s);
    // This frame is older than those of a session or a look, which were streamed.
    if (sessions_ != sessions_before || look_frames_ != look_frames_before) return;

    snapshot->illumination_test = last_test_;
    snapshot->color_map = published_map_;
    snapshot->color_map_origin = map_origin();
    const auto publish_start = Clock::now();
    snapshot->stage_times.illumination_ms = 1e3 * seconds_between(illumination_start, publish_start);
    channels_.metrics.add_stage_time(Stage::Capture, snapshot->stage_times.capture_ms / 1e3);
    channels_.metrics.add_stage_time(Stage::VisionLocalization, snapshot->stage_times.vision_localization_ms / 1e3);
    channels_.metrics.add_stage_time(Stage::Illumination, snapshot->stage_times.illumination_ms / 1e3);
    publish(std::move(snapshot));

    if (loop_.options_.wander && description_.can_move) {
      learner_.set_known_start(std::nullopt);  // it walks away from the start
      wander_.step(loop_.robot_, frame.time_s, map ? &localizer_.vision().labels() : nullptr);
    }
    if (paced_) pacer_.wait_for(frame.time_s, loop_.stop_requested_);
  }

  // The last frame's snapshot stays what readers see, marked ended.
  void source_ended() {
    const auto previous = channels_.snapshots.latest();
    if (!previous || previous->state != LoopState::Ended) {
      auto ended = previous ? std::make_shared<Snapshot>(*previous) : std::make_shared<Snapshot>();
      ended->state = LoopState::Ended;
      ended->source_kind = description_.kind;
      ended->frame_rate_hz = 0;
      ended->pose_estimate = localizer_.estimate();
      log(EventLevel::Info, "loop", "the source has no more frames");
      channels_.snapshots.publish(std::move(ended));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }

  void finish() {
    store_pending_revision();
    for (;;) {  // what was asked and not done
      std::optional<Command> command = deferred_.empty() ? channels_.commands.pop() : std::optional(std::move(deferred_.front()));
      if (!deferred_.empty()) deferred_.pop_front();
      if (!command) break;
      if (auto* learn = std::get_if<LearnIllumination>(&*command)) learn->ticket->fail("the daemon stopped before learning");
    }
    if (ticket_) ticket_->fail("the daemon stopped during the learning session");
    if (description_.can_move) loop_.robot_.stop_walking();
    log(EventLevel::Info, "loop", "loop stopped");
  }

  // `estimate` and `filter`: whichever localizer saw the frame (the loop's, or a learning session's).
  std::shared_ptr<Snapshot> frame_snapshot(const agent::CameraFrame& frame, const color::LabelImage* labels,
                                           const vision::FrameObjects* objects,
                                           const localization::PoseEstimate& estimate,
                                           const localization::ParticleFilter& filter) {
    auto snapshot = std::make_shared<Snapshot>();
    snapshot->robot_time_s = frame.time_s;
    snapshot->state = LoopState::Running;
    snapshot->source_kind = description_.kind;
    snapshot->frame = frame.image.clone();
    if (labels) snapshot->labels = labels->clone();
    if (objects) copy_detections(*objects, localizer_.structure(), snapshot->detections);
    snapshot->pose_estimate = estimate;
    copy_particles(filter, loop_.options_.max_streamed_particles, snapshot->particles);
    snapshot->planned_path = planned_path_;
    if (adapter_ && slots_[adapter_->current()].root)
      snapshot->current_illumination_id = std::to_string(*slots_[adapter_->current()].root);
    if (loop_.simulation_) {
      snapshot->true_pose = loop_.simulation_->true_pose();
      snapshot->lighting = loop_.simulation_->lighting();
    }
    return snapshot;
  }

  void publish(std::shared_ptr<Snapshot> snapshot) {
    const auto now = Clock::now();
    snapshot->sequence = ++sequence_;
    snapshot->frame_rate_hz = rate_.tick(now);
    snapshot->unix_time_s = unix_now();
    channels_.metrics.count_frame();
    channels_.metrics.set_loop_rate(snapshot->frame_rate_hz);
    channels_.snapshots.publish(std::move(snapshot));
  }

  std::string map_origin() const {
    if (!adapter_) return "no color map yet";
    const Slot& slot = slots_[adapter_->current()];
    std::string origin = "'" + slot.name + "': " + slot.origin;
    if (minor_updates_ > 0) origin += format(", %zu minor updates since", minor_updates_);
    return origin;
  }

  void publish_map() { published_map_ = adapter_ ? std::make_shared<const color::ColorMap>(adapter_->map()) : nullptr; }

  // Lighting applies at once; anything else waits while a session runs.
  void apply_commands(bool in_session) {
    if (!in_session) {
      while (!deferred_.empty() && !loop_.stop_requested_) {
        Command command = std::move(deferred_.front());
        deferred_.pop_front();
        apply(command);
      }
    }
    while (auto command = channels_.commands.pop()) {
      if (in_session && !std::holds_alternative<ChangeLighting>(*command)) {
        deferred_.push_back(std::move(*command));
      } else {
        apply(*command);
      }
    }
  }

  void apply(Command& command) {
    if (auto* lighting = std::get_if<ChangeLighting>(&command)) {
      if (!loop_.simulation_) return;
      loop_.simulation_->change_lighting(lighting->target, lighting->change, lighting->duration_s);
      log(EventLevel::Info, "loop",
          format("lighting → %.0f lux, %.0f K (%s over %.1f s)", lighting->target.lux, lighting->target.cct_k,
                 lighting->change == LightingChange::Step ? "step" : "ramp", lighting->duration_s));
    } else if (auto* use = std::get_if<UseIllumination>(&command)) {
      use_by_hand(*use);
    } else if (auto* learn = std::get_if<LearnIllumination>(&command)) {
      learn_now(*learn);
    }
  }

  void use_by_hand(const UseIllumination& use) {
    const IlluminationEntry& entry = *use.illumination;
    if (!vision::labels_follow_field_colors(*entry.color_map)) {
      log(EventLevel::Warning, "loop",
          "illumination '" + entry.name + "' cannot be used: its map's labels are not the field colors");
      return;
    }
    // A revision stands for its root; the root's newest revision is what the adapter holds for it. The adapter
    // is rebuilt from the catalog once the map in use, if revised, is stored there too.
    store_pending_revision();
    const IlluminationId root = entry.revision_of && channels_.catalog.find(*entry.revision_of) ? *entry.revision_of : entry.id;
    chosen_by_hand_ = ChosenByHand{root, "using illumination '" + entry.name + "': " + use.reason};
  }

  void learn_now(const LearnIllumination& request) {
    if (!description_.can_move) {
      request.ticket->fail("learning needs a robot that can move (this source is a " + description_.kind + ")");
      return;
    }
    ticket_ = request.ticket;
    const std::string name = request.name.empty() ? "learned " + utc_stamp(unix_now()) + " UTC" : request.name;
    std::optional<agent::KnownIllumination> learned = learner_.learn(name);
    const SessionSummary& summary = learner_.last_summary();
    if (!learned) {
      log(EventLevel::Warning, "learning.failed", "learning failed: " + summary.message);
      ticket_->fail("learning failed: " + summary.message);
      ticket_.reset();
      return;
    }
    log(EventLevel::Info, "learning.done", "learning session done: " + summary.message);
    adopt_learned(std::move(*learned), summary.message);
  }

  // A learned illumination joins what the adapter knows and is used; the writer stores it.
  void adopt_learned(agent::KnownIllumination learned, const std::string& summary) {
    store_pending_revision();
    std::vector<agent::KnownIllumination> known;
    if (adapter_) known.assign(adapter_->known().begin(), adapter_->known().end());
    known.push_back(std::move(learned));
    store_learned(known.back(), summary);
    adapter_ = std::make_unique<agent::IlluminationAdapter>(std::move(known), slots_.size() - 1,
                                                            loop_.options_.adapter, learner());
    minor_updates_ = 0;
    publish_map();
  }

  // Appends the slot of a newly learned illumination and has the writer store it; the ticket hears when.
  void store_learned(const agent::KnownIllumination& learned, const std::string& summary) {
    const std::string origin = "map learned autonomously (" + planner_method() + ")";
    IlluminationEntry entry = entry_from(learned, "autonomous", origin, loop_.robot_.now());
    std::shared_ptr<LearnTicket> ticket = std::exchange(ticket_, nullptr);
    EventLog& events = channels_.events;
    const double robot_time_s = loop_.robot_.now();
    const std::uint64_t token = channels_.writer.add(std::move(entry), [ticket, summary, &events, robot_time_s](const WriteResult& result) {
      if (!result.id) {
        events.append(EventLevel::Error, "learning.failed", "could not store the learned illumination: " + result.error, robot_time_s);
        if (ticket) ticket->fail("learned, but not stored: " + result.error);
        return;
      }
      const std::string line = "illumination '" + result.name + "' (id " + std::to_string(*result.id) + ") stored and in use; " + summary;
      events.append(EventLevel::Info, "learning.stored", line, robot_time_s);
      if (ticket) ticket->succeed(line);
    });
    slots_.push_back({std::nullopt, token, learned.name, origin});
  }

  std::string planner_method() const {
    return loop_.planner_.has_models() ? "planned with models from " + loop_.planner_.models_origin()
                                       : "structure-derived plan";
  }

  agent::IlluminationLearner* learner() { return description_.can_move ? &learner_ : nullptr; }

  void take_write_results() {
    for (const WriteResult& result : channels_.writer.take_results()) {
      for (Slot& slot : slots_) {
        if (slot.write_token != result.token) continue;
        slot.root = result.id;
        slot.name = result.name;
        slot.write_token = 0;
      }
      if (!result.id) log(EventLevel::Error, "loop", "the store refused '" + result.name + "': " + result.error);
    }
    // The catalog is read back only when nothing of ours is on its way there, and after the map in use, if
    // revised, is stored too.
    if (channels_.writer.in_flight() > 0) return;
    if (chosen_by_hand_) {
      if (pending_revision_) {
        store_pending_revision();
        return;
      }
      rebuild_from_catalog(chosen_by_hand_->root);
      log(EventLevel::Info, "loop", chosen_by_hand_->message);
      chosen_by_hand_.reset();
      return;
    }
    // Someone else changed the catalog (an import, a delete): the adapter learns of it when the stored roots
    // are not the adapter's (our own writes change the version too, not the roots).
    const std::uint64_t version = channels_.catalog.version();
    if (version == catalog_version_) return;
    std::set<IlluminationId> stored, known;
    for (const StoredKnowledge& k : stored_knowledge(channels_.catalog.entries()))
      if (vision::labels_follow_field_colors(*k.effective->color_map)) stored.insert(k.root->id);
    for (const Slot& slot : slots_)
      if (slot.root) known.insert(*slot.root);
    if (stored == known) {
      catalog_version_ = version;
      return;
    }
    if (pending_revision_) {
      store_pending_revision();
      return;
    }
    rebuild_from_catalog(adapter_ ? slots_[adapter_->current()].root : std::nullopt);
    log(EventLevel::Info, "loop", format("the stored illuminations changed: the adapter knows %zu", slots_.size()));
  }

  // The adapter anew over every stored illumination (each root with its newest revision), `prefer` in use if
  // stored, else the newest. Minor changes not yet stored and Ê start afresh.
  void rebuild_from_catalog(std::optional<IlluminationId> prefer) {
    catalog_version_ = channels_.catalog.version();
    std::vector<agent::KnownIllumination> known;
    std::vector<Slot> slots;
    for (const StoredKnowledge& k : stored_knowledge(channels_.catalog.entries())) {
      if (!vision::labels_follow_field_colors(*k.effective->color_map)) {
        if (warned_foreign_.insert(k.root->id).second)
          log(EventLevel::Warning, "loop",
              "illumination '" + k.root->name + "' is not used: its map's labels are not the field colors");
        continue;
      }
      known.push_back({k.root->name, *k.effective->color_map, *k.effective->statistics});
      slots.push_back({k.root->id, 0, k.root->name, k.effective->origin});
    }
    minor_updates_ = 0;
    slots_ = std::move(slots);
    if (known.empty()) {
      adapter_.reset();
      publish_map();
      return;
    }
    std::size_t current = known.size() - 1;
    for (std::size_t i = 0; i < slots_.size(); ++i)
      if (prefer && slots_[i].root == prefer) current = i;
    adapter_ = std::make_unique<agent::IlluminationAdapter>(std::move(known), current, loop_.options_.adapter, learner());
    publish_map();
  }

  void handle_adaptation(const agent::AdaptationStep& adapted, double time_s) {
    for (const agent::AdaptationEvent& event : adapted.events) {
      const bool notable = event.kind == agent::AdaptationEventKind::kNewIllumination ||
                           event.kind == agent::AdaptationEventKind::kLearningFailed;
      log(notable ? EventLevel::Warning : EventLevel::Info, source_of(event.kind), event.message, event.time_s);
      switch (event.kind) {
        case agent::AdaptationEventKind::kMinorUpdate:
          ++minor_updates_;
          pending_revision_ = PendingRevision{adapter_->current(), adapter_->map(),
                                              adapter_->tracked() ? *adapter_->tracked()
                                                                  : adapter_->known()[adapter_->current()].statistics,
                                              time_s};
          break;
        case agent::AdaptationEventKind::kSwitch:
          minor_updates_ = 0;
          store_pending_revision();
          break;
        case agent::AdaptationEventKind::kNewIllumination:
        case agent::AdaptationEventKind::kNotConfirmed: break;
        case agent::AdaptationEventKind::kLearned:
          minor_updates_ = 0;
          store_pending_revision();
          log(EventLevel::Info, "learning.done", "learning session done: " + learner_.last_summary().message, time_s);
          store_learned(adapter_->known().back(), learner_.last_summary().message);
          break;
        case agent::AdaptationEventKind::kLearningFailed:
          log(EventLevel::Warning, "learning.failed", learner_.last_summary().message, time_s);
          if (ticket_) ticket_->fail("learning failed: " + learner_.last_summary().message);
          ticket_.reset();
          break;
      }
    }
    if (adapted.map_changed) publish_map();
    if (adapted.test) record_test(*adapted.test);
  }

  void record_test(const agent::IlluminationTestRecord& record) {
    channels_.metrics.count_decision(decision_of(record.decision.action));
    const auto id_of = [this](std::size_t index) {
      return index < slots_.size() && slots_[index].root ? std::to_string(*slots_[index].root) : std::string("pending");
    };
    IlluminationTest test{record.time_s, {}, id_of(adapter_->current())};
    const auto known = adapter_->known();
    for (std::size_t i = 0; i < record.decision.known.size() && i < known.size(); ++i) {
      const illumination::RangeTest& range = record.decision.known[i];
      test.distances.push_back({id_of(i), range.average_distance, known[i].statistics.average_distances().mean,
                                range.upper_bound, range.within_range});
    }
    if (record.decision.tracked && adapter_->tracked()) {
      const illumination::RangeTest& range = *record.decision.tracked;
      test.distances.push_back({"tracked", range.average_distance, adapter_->tracked()->average_distances().mean,
                                range.upper_bound, range.within_range});
    }
    last_test_ = std::move(test);
  }

  // The newest minor revision of the map in use is stored at most every revision_period_s, and at once when
  // the loop leaves that map.
  void store_revision_when_due(double time_s) {
    if (!pending_revision_ || !slots_[pending_revision_->slot].root) return;
    const IlluminationId root = *slots_[pending_revision_->slot].root;
    const auto last = last_revision_s_.find(root);
    const bool left = !adapter_ || adapter_->current() != pending_revision_->slot;
    if (left || last == last_revision_s_.end() || time_s - last->second >= loop_.options_.revision_period_s)
      store_pending_revision();
  }

  void store_pending_revision() {
    if (!pending_revision_) return;
    if (!slots_[pending_revision_->slot].root) {
      // Its illumination is still on its way to the store, or the store refused it (then there is no root).
      if (slots_[pending_revision_->slot].write_token == 0) pending_revision_.reset();
      return;
    }
    const Slot& slot = slots_[pending_revision_->slot];
    IlluminationEntry entry;
    entry.name = slot.name + " · minor revision";
    entry.created_unix_s = unix_now();
    entry.created_robot_s = pending_revision_->time_s;
    entry.learned_how = "minor_revision";
    entry.origin = "map of '" + slot.name + "' revised after minor changes of the light";
    entry.statistics = std::make_shared<const illumination::IlluminationModel>(std::move(pending_revision_->statistics));
    entry.color_map = std::make_shared<const color::ColorMap>(std::move(pending_revision_->map));
    channels_.writer.add_revision(*slot.root, std::move(entry));
    last_revision_s_[*slot.root] = pending_revision_->time_s;
    pending_revision_.reset();
  }

  RobotLoop& loop_;
  LoopChannels channels_;
  const agent::RobotDescription description_;
  const bool paced_;
  Pacer pacer_;
  RateMeter rate_;
  Wander wander_;
  CaptureTimedRobot timed_robot_;
  agent::VignettingCorrectedRobot camera_;
  agent::LocalizingRobot localizer_;
  agent::LightDoubtGuard light_doubt_;
  std::mt19937_64 rng_;
  SessionLearner learner_;
  std::unique_ptr<agent::IlluminationAdapter> adapter_;
  std::vector<Slot> slots_;
  std::uint64_t catalog_version_ = 0;
  std::set<IlluminationId> warned_foreign_;
  std::optional<PendingRevision> pending_revision_;
  struct ChosenByHand {
    IlluminationId root;
    std::string message;
  };
  std::optional<ChosenByHand> chosen_by_hand_;  // applied once the writer is idle
  std::map<IlluminationId, double> last_revision_s_;
  std::size_t minor_updates_ = 0;  // since the map in use was adopted
  std::shared_ptr<const color::ColorMap> published_map_;
  std::optional<IlluminationTest> last_test_;
  std::deque<Command> deferred_;
  std::shared_ptr<LearnTicket> ticket_;  // of the session running, or about to
  std::vector<world::Pose2D> planned_path_;
  std::string learning_origin_;
  std::size_t learning_steps_done_ = 0;
  bool learning_map_dirty_ = false;
  std::size_t sessions_ = 0;
  std::size_t look_frames_ = 0;  // frames of the looks that confirm a new illumination
  std::uint64_t sequence_ = 0;
};

RobotLoop::RobotLoop(agent::Robot& robot, SimulationAccess* simulation, LoopWorld world, const LoopOptions& options,
                     LoopChannels channels, const LearningPlanner& planner)
    : robot_(robot),
      simulation_(simulation),
      world_(std::move(world)),
      options_(options),
      channels_(channels),
      planner_(planner) {}

RobotLoop::~RobotLoop() { stop(); }

void RobotLoop::start() {
  thread_ = std::thread([this] {
    Run run(*this);
    run.run();
  });
}

void RobotLoop::stop() {
  stop_requested_ = true;
  if (thread_.joinable()) thread_.join();
}

}  // namespace autocolor::daemon
