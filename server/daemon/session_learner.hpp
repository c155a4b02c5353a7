#pragma once
// The daemon's learner (Algorithm 1 lines 26-27, Algorithm 2): a learning session planned by LearningPlanner,
// run on the loop thread through the loop's own localizing robot, so the stream keeps showing every frame it
// takes. Both POST /api/v1/learn and the adapter's new-illumination branch learn through it.

#include <cstddef>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/agent/confirmation_look.hpp"
#include "core/agent/illumination_adapter.hpp"
#include "core/agent/localizing_robot.hpp"
#include "core/learning/known_color_tracker.hpp"
#include "core/learning/learning_session.hpp"
#include "server/daemon/learning_planner.hpp"

namespace autocolor::daemon {

// What the loop does while a session runs; called on the loop thread.
class LearningObserver {
 public:
  virtual ~LearningObserver() = default;
  // The name the next learned illumination gets (`index`: the adapter's number for it).
  virtual std::string name_for_new_illumination(std::size_t index) = 0;
  virtual void on_plan(const LearningPlan& plan, const learning::SessionStart& start, std::size_t total_steps) = 0;
  // A step failed and the rest was planned again from `from`, the believed pose (learning::Replanner).
  virtual void on_replan(const LearningPlan& plan, const world::Pose2D& from) = 0;
  // After each frame the session took; `session` holds what `known` made of it (nullptr: nothing known yet)
  // and the session's pose. False stops the session.
  virtual bool on_frame(const agent::CameraFrame& frame, const color::ColorMap* known,
                        const learning::KnownColorTracker& session) = 0;
  virtual void on_step(const learning::StepOutcome& outcome, std::size_t total_steps) = 0;
  // After each frame of the look that confirms a new illumination (agent::confirmation_look).
  virtual void on_look_frame(const agent::CameraFrame& frame) = 0;
};

// How a session went, for the job's result line and the event log.
struct SessionSummary {
  bool learned = false;  // a map and enough histograms came of it
  std::string message;   // one line: what was learned, what failed and why
  double robot_seconds = 0;
};

class SessionLearner final : public agent::IlluminationLearner {
 public:
  // Refers to everything given, which must outlive it.
  // The adapter's calls within `min_interval_s` of robot time after the last session ended learn nothing.
  SessionLearner(agent::LocalizingRobot& localizer, const LearningPlanner& planner,
                 const learning::SessionOptions& options, double min_interval_s, std::mt19937_64& rng,
                 LearningObserver& observer);

  std::optional<agent::KnownIllumination> learn_new_illumination(double time_s, std::size_t index) override;
  // The look before a new illumination is learned (agent::confirmation_look at the session's look-around tilt);
  // its frames go to the observer's on_look_frame().
  std::vector<agent::CameraFrame> confirmation_views(double time_s) override;
  // A session from where the robot stands (see set_known_start); the result is named `name`.
  std::optional<agent::KnownIllumination> learn(const std::string& name);
  // The robot stands at the field's known start pose: the loop put it there and it has not walked since. The next
  // session scans from it as known exactly; without it (nullopt, and after any session) a session starts from the
  // localizer's belief with the filter's spread.
  void set_known_start(const std::optional<world::Pose2D>& pose) { known_start_ = pose; }

  const SessionSummary& last_summary() const { return summary_; }

 private:
  agent::LocalizingRobot& localizer_;
  const LearningPlanner& planner_;
  learning::SessionOptions options_;
  agent::ConfirmationLookOptions look_;
  double min_interval_s_;
  std::optional<double> last_ended_s_;
  std::optional<world::Pose2D> known_start_;
  std::mt19937_64& rng_;
  LearningObserver& observer_;
  SessionSummary summary_;
};

}  // namespace autocolor::daemon
