#pragma once
// The paper's Table I on the simulated robot: per configuration, the planner's training phase (MEM and FM),
// then from each start pose the global plan, the heuristic one of [7] and a random feasible one, each executed
// by a learning session (core/learning) that tracks its pose with the lines and landmarks of the colors known
// so far (or, to compare, landmarks only or dead reckoning) and, after a failed step, plans the rest again with
// the same planner; a plan succeeds when every color is learned and
// the map reaches `min_recall` on each color's object pixels over `eval_frames` ground-truth frames. The first
// successful global map of each configuration is then measured for localization (the localize experiment) and
// compared with a map trained on `labelled_frames` ground-truth frames (the hand-labelled baseline).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "server/cli/experiments/localize_experiment.hpp"

namespace autocolor::experiments {

// How the sessions track the pose: learning::KnownColorTracker (lines and landmarks), learning::LocalizingTracker
// (landmarks only) or learning::DeadReckoning.
enum class SessionTracker { LinesAndLandmarks, Landmarks, DeadReckoning };

struct Table1Options {
  int starts = 15;               // start poses per configuration (the scenario's, in order)
  std::uint64_t seed = 1;
  std::size_t training_moves = 2000;
  int eval_frames = 20;
  int labelled_frames = 30;
  double min_recall = 0.90;
  int localization_trials = 15, localization_poses = 10;
  SessionTracker tracker = SessionTracker::LinesAndLandmarks;
  // Each session first calibrates the camera's vignetting from the start pose's carpet (learning::calibrate_camera)
  // and learns on corrected frames; its map is scored and localizes on frames corrected the same way.
  bool correct_vignetting = true;
  // A step that fails has the rest planned again by its own planner from where the robot then stands
  // (learning::Replanner); false runs each plan open loop, as the paper does.
  bool replan_failed_steps = true;
  // To rerun some of a run's plans alone: only these starts (all when empty) and planners ("global",
  // "heuristic", "random"; all when empty) are executed. The plans and seeds are the full run's, so each run
  // repeats the full run's exactly.
  std::vector<int> only_starts;
  std::vector<std::string> only_planners;

  std::string validation_error() const;  // empty when valid
};

struct PlannerScore {
  int plans = 0, successes = 0;  // plans found / executed successfully
  std::vector<double> search_ms;
};

// One executed plan: what it learned and why it failed, if it did.
struct Table1Run {
  std::string config, planner;
  int start = 0;
  bool success = false;
  std::vector<std::string> learned, unlearned;  // "color: last message" of every step learned / not learned
  int replans = 0;                              // plans made after a failed step
  std::vector<std::string> extended;  // "color: message" of every later view that refitted a learned color
  std::string camera;                           // the camera calibration's message (empty when not calibrated)
  std::vector<std::pair<std::string, double>> recall;  // per target color present in the evaluation frames
};

struct Table1Result {
  std::vector<Table1Run> runs;
  std::vector<std::string> configs;
  int starts = 0;  // executed per configuration
  PlannerScore global, heuristic, random;
  std::vector<double> robot_seconds_to_learn;  // of the global plans' sessions, successful or not
  std::vector<double> mem_train_ms;             // per configuration
  std::vector<double> segmentation_learned, segmentation_labeled;  // accuracy per map over the eval frames
  std::vector<LocalizeExperimentResult> localization_learned, localization_labeled;  // per configuration
};

// Throws std::invalid_argument for invalid options or a scenario with fewer start poses than `starts`.
Table1Result run_table1_experiment(const std::vector<scenario::Scenario>& scenarios, const Table1Options& options);

}  // namespace autocolor::experiments
