#include "server/daemon/session_learner.hpp"

#include <cstdio>
#include <stdexcept>

namespace autocolor::daemon {
namespace {

// The session's pose tracker (lines and the known colors' landmarks, as Table I's sessions) with the loop
// watching each frame: it streams it, applies lighting commands, keeps the pace, and may stop the session (the
// daemon is stopping).
class ObservedTracker final : public learning::PoseTracker {
 public:
  ObservedTracker(agent::LocalizingRobot& localizer, std::mt19937_64& rng, LearningObserver& observer)
      : tracker_(localizer.robot(), localizer.structure(), rng), observer_(observer) {}

  void start_at(const world::Pose2D& start) override {
    tracker_.start_at(start);
    started = true;
  }
  std::optional<agent::CameraFrame> next_frame(const color::ColorMap* known) override {
    auto frame = tracker_.next_frame(known);
    if (frame && !observer_.on_frame(*frame, known, tracker_)) {
      stopped = true;
      return std::nullopt;  // the session ends as if the camera had
    }
    return frame;
  }
  void on_walk_started() override { tracker_.on_walk_started(); }
  world::Pose2D pose() const override { return tracker_.pose(); }
  learning::PoseUncertainty uncertainty() const override { return tracker_.uncertainty(); }

  bool started = false, stopped = false;

 private:
  learning::KnownColorTracker tracker_;
  LearningObserver& observer_;
};

std::string describe(const learning::SessionResult& result) {
  std::string learned, failed;
  for (const learning::StepOutcome& step : result.steps) {
    const std::string color(color::name_of(step.color));
    if (step.learned) {
      if (learned.find(color) == std::string::npos) learned += (learned.empty() ? "" : ", ") + color;
    } else {
      failed += "; " + color + " not learned: " + step.message;
    }
  }
  std::string refitted;
  for (const learning::ColorExtension& extension : result.extensions)
    refitted += "; " + std::string(color::name_of(extension.color)) + " refitted from a later view in another light";
  char time[64];
  std::snprintf(time, sizeof time, " in %.1f s of robot time", result.robot_seconds);
  return "learned " + (learned.empty() ? std::string("nothing") : learned) + time + refitted + failed;
}

}  // namespace

SessionLearner::SessionLearner(agent::LocalizingRobot& localizer, const LearningPlanner& planner,
                               const learning::SessionOptions& options, double min_interval_s,
                               std::mt19937_64& rng, LearningObserver& observer)
    : localizer_(localizer),
      planner_(planner),
      options_(options),
      min_interval_s_(min_interval_s),
      rng_(rng),
      observer_(observer) {
  look_.tilt_rad = options.localize_tilt_rad;
}

std::vector<agent::CameraFrame> SessionLearner::confirmation_views(double /*time_s*/) {
  return agent::confirmation_look(localizer_.robot(), look_,
                                  [&](const agent::CameraFrame& frame) { observer_.on_look_frame(frame); });
}

std::optional<agent::KnownIllumination> SessionLearner::learn_new_illumination(double time_s, std::size_t index) {
  if (last_ended_s_ && time_s - *last_ended_s_ < min_interval_s_) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "not learning again: the last session ended %.0f s ago (the adapter may start one every %.0f s)",
                  time_s - *last_ended_s_, min_interval_s_);
    summary_ = {false, text, 0};
    return std::nullopt;
  }
  return learn(observer_.name_for_new_illumination(index));
}

std::optional<agent::KnownIllumination> SessionLearner::learn(const std::string& name) {
  summary_ = {};
  agent::Robot& robot = localizer_.robot();
  robot.stop_walking();
  // Away from the known start the robot only believes where it stands: the session scans with the filter's spread.
  const learning::SessionStart start =
      known_start_ ? learning::SessionStart(*known_start_) : learning::believed_start(localizer_.estimate());
  known_start_.reset();
  ObservedTracker tracker(localizer_, rng_, observer_);
  learning::SessionResult result;
  try {
    const LearningPlan plan = planner_.plan(start.pose);
    // Green and white by scanning, then one step per planned color; a replan replaces the steps not yet taken.
    std::size_t steps_done = 0, total_steps = 2 + plan.steps.size();
    observer_.on_plan(plan, start, total_steps);
    const learning::Replanner replan = [&](const learning::ReplanRequest& request) {
      std::optional<LearningPlan> again = planner_.replan(request);
      if (!again) return std::vector<learning::LearningStep>{};
      total_steps = steps_done + again->steps.size();
      observer_.on_replan(*again, request.believed);
      return again->steps;
    };
    result = learning::run_learning_session(
        robot, localizer_.structure(), start, plan.steps, tracker, options_, rng_,
        [&](const learning::StepOutcome& outcome) {
          ++steps_done;
          observer_.on_step(outcome, total_steps);
        },
        replan);
  } catch (const std::exception& error) {
    robot.stop_walking();
    if (tracker.started) localizer_.start_at(tracker.pose(), rng_);  // the localizer saw none of its frames
    last_ended_s_ = robot.now();
    summary_.message = tracker.stopped ? "the session was stopped (the daemon is stopping)"
                                       : std::string("the session failed: ") + error.what();
    return std::nullopt;
  }
  robot.stop_walking();
  localizer_.start_at(tracker.pose(), rng_);  // the localizer saw none of the session's frames
  last_ended_s_ = robot.now();
  summary_.robot_seconds = result.robot_seconds;
  summary_.message = describe(result);
  if (!result.colors.map()) {
    summary_.message += "; no color was learned, so there is no map";
    return std::nullopt;
  }
  if (result.illumination_histograms.size() < illumination::IlluminationModel::kMinHistograms) {
    summary_.message += "; too few frames for the illumination's statistics";
    return std::nullopt;
  }
  summary_.learned = true;
  return agent::KnownIllumination{name, *result.colors.map(),
                                  illumination::IlluminationModel(result.illumination_histograms)};
}

}  // namespace autocolor::daemon
