#include "server/cli/experiments/table1_experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>

#include "core/agent/corrected_robot.hpp"
#include "core/color/evaluation.hpp"
#include "core/color/training.hpp"
#include "core/learning/camera_calibration.hpp"
#include "core/learning/known_color_tracker.hpp"
#include "core/learning/learning_session.hpp"
#include "core/learning/localizing_tracker.hpp"
#include "core/learning/planned_steps.hpp"
#include "core/planning/baselines.hpp"
#include "core/planning/sequence_search.hpp"
#include "robot/sim/random_views.hpp"
#include "robot/sim/simulated_robot.hpp"
#include "robot/training/training_phase.hpp"

namespace autocolor::experiments {

std::string Table1Options::validation_error() const {
  if (starts < 1) return "starts must be >= 1";
  if (training_moves < 10) return "training_moves must be >= 10";
  if (eval_frames < 1 || labelled_frames < 1) return "eval_frames and labelled_frames must be >= 1";
  if (!(min_recall > 0 && min_recall <= 1)) return "min_recall must be in (0, 1]";
  if (localization_trials < 0 || localization_poses < 1) return "localization_trials must be >= 0, poses >= 1";
  for (int start : only_starts)
    if (start < 0 || start >= starts)
      return "start " + std::to_string(start) + " is not one of the " + std::to_string(starts) + " starts";
  for (const std::string& planner : only_planners)
    if (planner != "global" && planner != "heuristic" && planner != "random")
      return "planner '" + planner + "' is not global, heuristic or random";
  return {};
}

namespace {

using Clock = std::chrono::steady_clock;
double milliseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

const std::vector<color::FieldColor> kLearnedColors = {color::FieldColor::Green, color::FieldColor::White,
                                                       color::FieldColor::Pink, color::FieldColor::Yellow,
                                                       color::FieldColor::Blue};

bool selected(const std::vector<int>& only, int start) {
  return only.empty() || std::find(only.begin(), only.end(), start) != only.end();
}
bool selected(const std::vector<std::string>& only, const std::string& planner) {
  return only.empty() || std::find(only.begin(), only.end(), planner) != only.end();
}

const std::vector<std::string>& field_color_names() {
  static const std::vector<std::string> names(color::kFieldColorNames.begin(), color::kFieldColorNames.end());
  return names;
}

// Every target color learned, and the map's recall on each at least `min_recall` (colors absent from the
// frames do not count against it).
bool plan_succeeded(const learning::SessionResult& session, const color::SegmentationScore& score, double min_recall) {
  for (color::FieldColor c : kLearnedColors) {
    if (!session.colors.knows(c)) return false;
    const color::LabelScore& label = score.per_label[color::label_of(c)];
    if (label.support > 0 && !(label.recall() >= min_recall)) return false;
  }
  return true;
}

struct Execution {
  bool success = false;
  learning::SessionResult session;
  std::optional<color::Vignetting> vignetting;  // the frames' correction, when the camera was calibrated
  double robot_seconds = 0;                      // the calibration's and the session's
  double accuracy = 0;
  Table1Run run;
};

// The evaluation frames as a camera corrected by `vignetting` delivers them.
std::vector<color::LabelledFrame> corrected_frames(const std::vector<color::LabelledFrame>& frames,
                                                   const color::Vignetting& vignetting) {
  const color::VignettingCorrection correction(vignetting, color::CameraResponseModel({}),
                                               frames.empty() ? cv::Size(1, 1) : frames.front().image.size());
  std::vector<color::LabelledFrame> corrected;
  for (const color::LabelledFrame& frame : frames) {
    color::LabelledFrame copy{color::YccImage(), frame.labels};
    correction.apply(frame.image, copy.image);
    corrected.push_back(std::move(copy));
  }
  return corrected;
}

using MakePlan = std::function<std::optional<planning::Plan>(const planning::PlanStart&)>;

// A failed step's replan by the planner that made the plan.
learning::Replanner replanner_of(const MakePlan& make_plan) {
  return [make_plan](const learning::ReplanRequest& request) {
    const std::optional<planning::Plan> plan = make_plan(learning::plan_start(request));
    return plan ? learning::learning_steps(*plan) : std::vector<learning::LearningStep>{};
  };
}

Execution execute(const scenario::Scenario& scenario, std::size_t start, const planning::Plan& plan,
                  const MakePlan& replan, const std::vector<color::LabelledFrame>& eval_frames,
                  const Table1Options& options, std::uint64_t seed) {
  sim::SimulatedRobotOptions robot_options;
  robot_options.start_pose_index = start;
  robot_options.seed = seed;
  sim::SimulatedRobot simulated(scenario, robot_options);
  agent::VignettingCorrectedRobot robot(simulated);
  std::mt19937_64 filter_rng(seed + 7);
  agent::LocalizingRobot localizing(robot, scenario.field);
  learning::DeadReckoning dead_reckoning(robot);
  learning::LocalizingTracker landmarks(localizing, filter_rng);
  learning::KnownColorTracker lines_and_landmarks(robot, scenario.field, filter_rng);
  learning::PoseTracker& tracker =
      options.tracker == SessionTracker::LinesAndLandmarks ? static_cast<learning::PoseTracker&>(lines_and_landmarks)
      : options.tracker == SessionTracker::Landmarks       ? static_cast<learning::PoseTracker&>(landmarks)
                                                           : dead_reckoning;
  const std::vector<learning::LearningStep> steps = learning::learning_steps(plan);
  std::mt19937_64 rng(seed);
  // How far the believed pose was from the truth when each step looked (the robot stands still meanwhile).
  std::vector<std::string> pose_errors;
  const auto record_pose_error = [&](const learning::StepOutcome& step) {
    const world::Pose2D error = world::between(simulated.true_pose(), step.believed_pose);
    std::ostringstream text;
    const auto pose_text = [](const world::Pose2D& pose) {
      return "(" + std::to_string(std::lround(pose.x)) + ", " + std::to_string(std::lround(pose.y)) + ", " +
             std::to_string(std::lround(world::rad_to_deg(pose.theta))) + " deg)";
    };
    text << std::lround(std::hypot(error.x, error.y)) << " mm, " << std::lround(std::abs(world::rad_to_deg(error.theta)))
         << " deg; stood at " << pose_text(simulated.true_pose());
    if (step.target) text << ", planned " << pose_text(*step.target);
    pose_errors.push_back(text.str());
  };
  Execution execution;
  const double started_s = robot.now();
  if (options.correct_vignetting) {
    const learning::CameraCalibrationOptions calibration_options;
    const learning::CameraCalibration calibration =
        learning::calibrate_camera(robot, scenario.field, scenario.start_poses.at(start), calibration_options);
    execution.run.camera = calibration.estimate.message;
    if (calibration.estimate.ok) execution.vignetting = calibration.estimate.vignetting;
  }
  execution.session = learning::run_learning_session(robot, scenario.field, scenario.start_poses.at(start), steps,
                                                     tracker, {}, rng, record_pose_error,
                                                     options.replan_failed_steps ? replanner_of(replan) : nullptr);
  execution.robot_seconds = robot.now() - started_s;
  for (std::size_t i = 0; i < execution.session.steps.size(); ++i) {
    const learning::StepOutcome& step = execution.session.steps[i];
    execution.run.replans = std::max(execution.run.replans, step.replan);
    (step.learned ? execution.run.learned : execution.run.unlearned)
        .push_back(std::string(color::name_of(step.color)) + ": " + step.message +
                   (step.learned ? " -> " + step.model + " model" : "") + " [pose error " + pose_errors.at(i) + "]");
  }
  for (const learning::ColorExtension& extension : execution.session.extensions)
    execution.run.extended.push_back(std::string(color::name_of(extension.color)) + ": " + extension.message);
  if (const color::ColorMap* map = execution.session.colors.map()) {
    const color::SegmentationScore score = color::evaluate_segmentation(
        *map, execution.vignetting ? corrected_frames(eval_frames, *execution.vignetting) : eval_frames,
        field_color_names());
    execution.accuracy = score.accuracy();
    execution.success = plan_succeeded(execution.session, score, options.min_recall);
    for (color::FieldColor c : kLearnedColors)
      if (score.per_label[color::label_of(c)].support > 0)
        execution.run.recall.emplace_back(color::name_of(c), score.per_label[color::label_of(c)].recall());
  }
  execution.run.start = static_cast<int>(start);
  execution.run.success = execution.success;
  return execution;
}

}  // namespace

Table1Result run_table1_experiment(const std::vector<scenario::Scenario>& scenarios, const Table1Options& options) {
  if (const std::string error = options.validation_error(); !error.empty())
    throw std::invalid_argument("table1: " + error);
  Table1Result result;
  for (int start = 0; start < options.starts; ++start) result.starts += selected(options.only_starts, start);
  for (std::size_t config = 0; config < scenarios.size(); ++config) {
    const scenario::Scenario& scene = scenarios[config];
    if (static_cast<int>(scene.start_poses.size()) < options.starts)
      throw std::invalid_argument("table1: scenario " + scene.name + " has " + std::to_string(scene.start_poses.size()) +
                                  " start poses, fewer than --starts " + std::to_string(options.starts));
    result.configs.push_back(scene.name);
    const std::uint64_t config_seed = options.seed + 1000 * config;
    std::mt19937_64 rng(config_seed);

    // Algorithm 2 lines 1-5.
    const planning::PoseGrid grid = planning::PoseGrid::over_play_area(scene.field.play_length_mm, scene.field.play_width_mm);
    planner_training::TrainingPhaseOptions training;
    training.moves = options.training_moves;
    planner_training::TrainingPhaseResult phase = planner_training::run_training_phase(scene, grid, training, rng);
    const auto train_start = Clock::now();
    const planning::MotionErrorModel mem = planning::MotionErrorModel::train(phase.moves);
    result.mem_train_ms.push_back(milliseconds_since(train_start));
    const planning::FeasibilityModel fm = planning::FeasibilityModel::build(scene.field, grid, {}, phase.counts);
    const planning::PathEvaluator evaluator(fm, mem, {});

    const std::vector<color::LabelledFrame> eval_frames =
        sim::render_labelled_frames(scene, scene.lighting.at(0), options.eval_frames, config_seed + 1);
    std::optional<color::ColorMap> first_learned;
    std::optional<color::Vignetting> first_learned_vignetting;  // the correction it was learned and used with
    for (int start = 0; start < options.starts; ++start) {
      const world::Pose2D start_pose = scene.start_poses[static_cast<std::size_t>(start)];
      const std::uint64_t run_seed = config_seed + 10 + static_cast<std::uint64_t>(start);
      // Drawn for every start, so that a later start's random plan is the full run's.
      const std::optional<planning::Plan> random = planning::random_feasible_plan(evaluator, start_pose, rng);
      if (!selected(options.only_starts, start)) continue;
      // Random replans draw from their own generator, so that the starts' first random plans stay the full run's.
      std::mt19937_64 random_replans(run_seed + 11);
      const auto score = [&](const std::function<std::optional<planning::Plan>()>& make_plan, const MakePlan& replan,
                             PlannerScore& planner, bool is_global, const char* name) {
        if (!selected(options.only_planners, name)) return;
        const std::optional<planning::Plan> plan = make_plan();
        if (!plan) return;
        ++planner.plans;
        Execution execution =
            execute(scene, static_cast<std::size_t>(start), *plan, replan, eval_frames, options, run_seed);
        planner.successes += execution.success;
        execution.run.config = scene.name;
        execution.run.planner = name;
        result.runs.push_back(execution.run);
        if (!is_global) return;
        result.robot_seconds_to_learn.push_back(execution.robot_seconds);
        if (execution.session.colors.map()) result.segmentation_learned.push_back(execution.accuracy);
        if (execution.success && !first_learned) {
          first_learned = *execution.session.colors.map();
          first_learned_vignetting = execution.vignetting;
        }
      };
      const MakePlan global = [&](const planning::PlanStart& from) { return planning::search_plan(evaluator, from).plan; };
      const MakePlan heuristic = [&](const planning::PlanStart& from) {
        return planning::heuristic_plan(evaluator, scene.field, from);
      };
      score(
          [&] {
            const auto search_start = Clock::now();
            std::optional<planning::Plan> plan = global(start_pose);
            result.global.search_ms.push_back(milliseconds_since(search_start));
            return plan;
          },
          global, result.global, true, "global");
      score([&] { return heuristic(start_pose); }, heuristic, result.heuristic, false, "heuristic");
      score([&] { return random; },
            [&](const planning::PlanStart& from) {
              return planning::random_feasible_plan(evaluator, from, random_replans);
            },
            result.random, false, "random");
    }

    // The hand-labelled baseline, and localization with both maps.
    color::TrainingOptions labelled_training;
    std::mt19937_64 labelled_rng(config_seed + 2);
    const std::vector<color::LabelledFrame> labelled_frames =
        sim::render_labelled_frames(scene, scene.lighting.at(0), options.labelled_frames, config_seed + 3);
    const color::ColorMap labelled =
        color::train_color_map(labelled_frames, field_color_names(), labelled_training, labelled_rng).map;
    result.segmentation_labeled.push_back(color::evaluate_segmentation(labelled, eval_frames, field_color_names()).accuracy());
    if (options.localization_trials > 0) {
      LocalizeExperimentOptions localize;
      localize.trials = options.localization_trials;
      localize.poses = options.localization_poses;
      localize.seed = config_seed + 4;
      result.localization_labeled.push_back(run_localize_experiment(scene, labelled, localize));
      if (first_learned) {
        localize.vignetting = first_learned_vignetting;
        result.localization_learned.push_back(run_localize_experiment(scene, *first_learned, localize));
      }
    }
  }
  return result;
}

}  // namespace autocolor::experiments
