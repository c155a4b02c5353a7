#include "server/cli/experiments/unknown_experiment.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/agent/confirmation_look.hpp"
#include "core/agent/light_doubt_guard.hpp"
#include "core/agent/localizing_robot.hpp"
#include "core/learning/known_color_tracker.hpp"
#include "core/learning/planned_steps.hpp"
#include "core/learning/structure_plan.hpp"
#include "core/planning/path_evaluation.hpp"
#include "core/planning/sequence_search.hpp"
#include "robot/sim/random_views.hpp"
#include "robot/training/training_phase.hpp"
#include "server/cli/experiments/adaptation_setup.hpp"

namespace autocolor::experiments {

using color::FieldColor;

std::string UnknownLightOptions::validation_error() const {
  if (!(change_at_s > 0 && known_returns_at_s > change_at_s && unknown_returns_at_s > known_returns_at_s &&
        end_s > unknown_returns_at_s))
    return "the light's times must increase: change_at_s < known_returns_at_s < unknown_returns_at_s < end_s";
  if (evaluation_frames < 1) return "evaluation_frames must be >= 1";
  if (global_planner && planner_training_moves < 1) return "planner_training_moves must be >= 1";
  if (const std::string error = session.validation_error(); !error.empty()) return "session: " + error;
  return adapter.validation_error();
}

namespace {

// Algorithm 2 lines 1-5 on the scenario's field: the training phase, then the motion error and feasibility
// models the search evaluates paths with.
struct GlobalPlanner {
  GlobalPlanner(const scenario::Scenario& scenario, std::size_t moves, std::mt19937_64& rng)
      : grid(planning::PoseGrid::over_play_area(scenario.field.play_length_mm, scenario.field.play_width_mm)),
        phase(train(scenario, grid, moves, rng)),
        motion_error(planning::MotionErrorModel::train(phase.moves)),
        feasibility(planning::FeasibilityModel::build(scenario.field, grid, {}, phase.counts)),
        evaluator(feasibility, motion_error, {}) {}

  static planner_training::TrainingPhaseResult train(const scenario::Scenario& scenario, const planning::PoseGrid& grid,
                                                     std::size_t moves, std::mt19937_64& rng) {
    planner_training::TrainingPhaseOptions options;
    options.moves = moves;
    return planner_training::run_training_phase(scenario, grid, options, rng);
  }

  planning::PoseGrid grid;
  planner_training::TrainingPhaseResult phase;
  planning::MotionErrorModel motion_error;
  planning::FeasibilityModel feasibility;
  planning::PathEvaluator evaluator;
};

// Algorithm 1 lines 26–27 through the learning session on the same robot, planned from where it believes it
// stands by Algorithm 2 (or, without a planner or when the search finds no path, by the structure).
class SessionLearner final : public agent::IlluminationLearner {
 public:
  SessionLearner(agent::LocalizingRobot& localizer, const world::FieldStructure& field,
                 const learning::SessionOptions& options, const GlobalPlanner* planner, std::mt19937_64& rng)
      : localizer_(localizer), field_(field), options_(options), planner_(planner), rng_(rng) {
    look_.tilt_rad = options.localize_tilt_rad;
  }

  // As the daemon's learner: a look beside what is in view before a new light is learned.
  std::vector<agent::CameraFrame> confirmation_views(double /*time_s*/) override {
    return agent::confirmation_look(localizer_.robot(), look_);
  }

  std::optional<agent::KnownIllumination> learn_new_illumination(double time_s, std::size_t index) override {
    ++calls;
    const std::vector<learning::LearningStep> plan = plan_from(localizer_.believed_pose());
    // The session tracks its pose with the lines and landmarks of what it has learned so far (as Table I's do);
    // the robot's localizer, which saw none of its frames, then restarts where the session ended.
    learning::KnownColorTracker tracker(localizer_.robot(), field_, rng_);
    // A failed step has the rest planned again, as the daemon's sessions and Table I's.
    const learning::Replanner replan = [&](const learning::ReplanRequest& request) {
      if (!planner_) return std::vector<learning::LearningStep>{};
      const planning::SearchResult searched = planning::search_plan(planner_->evaluator, learning::plan_start(request));
      return searched.plan ? learning::learning_steps(*searched.plan) : std::vector<learning::LearningStep>{};
    };
    const learning::SessionResult result =
        learning::run_learning_session(localizer_.robot(), field_, learning::believed_start(localizer_.estimate()), plan,
                                       tracker, options_, rng_, {}, replan);
    localizer_.start_at(result.believed_pose, rng_);
    learn_s = localizer_.robot().now() - time_s;
    if (!result.colors.map() || result.illumination_histograms.size() < illumination::IlluminationModel::kMinHistograms) {
      message = "the session learned no map or too few histograms";
      return std::nullopt;
    }
    for (const learning::StepOutcome& step : result.steps)
      if (!step.learned) message += std::string(color::name_of(step.color)) + ": " + step.message + "; ";
    return agent::KnownIllumination{"learned #" + std::to_string(index), *result.colors.map(),
                                    illumination::IlluminationModel(result.illumination_histograms)};
  }

  int calls = 0;
  double learn_s = 0;
  std::string message, plan_method;

 private:
  std::vector<learning::LearningStep> plan_from(const world::Pose2D& start) {
    if (!planner_) {
      plan_method = "structure-derived plan (no planner)";
      return learning::structure_plan(field_);
    }
    const planning::SearchResult searched = planning::search_plan(planner_->evaluator, start);
    if (!searched.plan) {
      plan_method = "structure-derived plan (the global planner found no path)";
      return learning::structure_plan(field_);
    }
    plan_method = "global planner (p = " + std::to_string(searched.plan->success_probability) + ")";
    return learning::learning_steps(*searched.plan);
  }

  agent::LocalizingRobot& localizer_;
  const world::FieldStructure& field_;
  learning::SessionOptions options_;
  const GlobalPlanner* planner_;
  std::mt19937_64& rng_;
  agent::ConfirmationLookOptions look_;
};

double mean_accuracy(const color::ColorMap& map, const std::vector<color::LabelledFrame>& frames) {
  double sum = 0;
  for (const color::LabelledFrame& frame : frames) sum += segmentation_accuracy(map.apply(frame.image), frame.labels);
  return sum / static_cast<double>(frames.size());
}

}  // namespace

UnknownLightResult run_unknown_light_experiment(const scenario::Scenario& base, const UnknownLightOptions& options) {
  if (const std::string error = options.validation_error(); !error.empty())
    throw std::invalid_argument("unknown-light experiment: " + error);
  std::mt19937_64 master(options.seed);
  agent::KnownIllumination known =
      baseline_illumination(base, options.known, "known: " + lighting_name(options.known), master());
  const color::ColorMap known_map = known.map;

  using scenario::Transition;
  scenario::Scenario scenario = with_lighting(
      base, scenario::LightingSchedule({{0, options.known, Transition::Step},
                                        {options.change_at_s, options.unknown, Transition::Step},
                                        {options.known_returns_at_s, options.known, Transition::Step},
                                        {options.unknown_returns_at_s, options.unknown, Transition::Step}}));
  sim::SimulatedRobotOptions robot_options;
  robot_options.seed = master();
  sim::SimulatedRobot robot(scenario, robot_options);
  std::mt19937_64 rng(master());
  agent::LocalizingRobot localizer(robot, base.field);
  localizer.start_at(scenario.start_poses.front(), rng);
  std::mt19937_64 planner_rng(master());
  const std::optional<GlobalPlanner> planner =
      options.global_planner ? std::optional<GlobalPlanner>(std::in_place, base, options.planner_training_moves, planner_rng)
                             : std::nullopt;
  SessionLearner learner(localizer, base.field, options.session, planner ? &*planner : nullptr, rng);
  agent::IlluminationAdapter adapter({std::move(known)}, 0, options.adapter, &learner);

  agent::LightDoubtGuard light_doubt;
  UnknownLightResult result;
  while (robot.now() < options.end_s) {
    robot.set_head(options.scan.at(robot.now()));
    const agent::LocalizedFrame* step = localizer.step(&adapter.map(), rng);
    if (!step) throw std::logic_error("the simulated robot's camera ended");  // it never does: a bug
    const double time_s = step->frame.time_s;
    const agent::AdaptationStep adapted =
        adapter.observe(step->frame.image, localizer.vision().labels(), *step->objects, time_s);
    light_doubt.after_observe(adapted, localizer, rng);
    for (const agent::AdaptationEvent& event : adapted.events) {
      result.events.push_back(event);
      if (event.kind == agent::AdaptationEventKind::kNewIllumination && !result.detected) {
        result.detected = true;
        result.detect_s = event.time_s - options.change_at_s;  // once the look before learning is done
      }
      if (event.kind == agent::AdaptationEventKind::kLearned) result.learned = true;
      if (event.kind == agent::AdaptationEventKind::kSwitch && time_s >= options.known_returns_at_s) {
        if (time_s < options.unknown_returns_at_s && event.to == 0) result.recognised_known_again = true;
        if (time_s >= options.unknown_returns_at_s && event.to == 1) result.recognised_unknown_again = true;
      }
    }
  }
  result.learnings = learner.calls;
  result.learn_s = learner.learn_s;
  result.learn_message = learner.message;
  result.plan_method = learner.plan_method;
  result.illuminations = adapter.known().size();

  const std::vector<color::LabelledFrame> frames =
      sim::render_labelled_frames(base, options.unknown, options.evaluation_frames, master());
  result.accuracy_known_map = mean_accuracy(known_map, frames);
  if (adapter.known().size() > 1) result.accuracy_learned = mean_accuracy(adapter.known()[1].map, frames);
  result.accuracy_baseline =
      mean_accuracy(baseline_illumination(base, options.unknown, "baseline", master()).map, frames);
  return result;
}

}  // namespace autocolor::experiments
