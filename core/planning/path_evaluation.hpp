#pragma once
// Evaluating a motion sequence (paper §V-B3): the MEM gives the error each move adds, the FM the chance of
// learning the step's color where the robot actually ends up.
//
// - The move of a step goes from where the robot believes it is (the previous target, or the start) to the
//   step's target, as the legs the FM's router walks around the field's objects; the MEM predicts each leg's
//   error from that leg and the colors known while making it, and a move's legs add up as below.
// - Errors accumulate per axis as a root sum of squares (independent errors): E_k = sqrt(E_{k-1}² + e_k²).
// - "The vector sum of the error and the target pose provides the actual pose": the actual pose lies within
//   ±E_k of the target, so the step's success probability is the FM's smallest probability over the target and
//   the six poses displaced by ±E_k along each axis of the robot's frame (the color must be learnable wherever
//   within its expected error the robot stands). This never exceeds the FM's value at the target itself.
// - A path's success probability is the product of its steps'; its cost is the final error,
//   hypot(E_x, E_y) + heading_weight · E_θ. Both only worsen as a path grows, which makes pruning exact.

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/planning/color_set.hpp"
#include "core/planning/feasibility_model.hpp"
#include "core/planning/motion_error_model.hpp"
#include "core/world/pose.hpp"

namespace autocolor::planning {

struct PathOptions {
  double min_success_probability = 0.5;   // paths below this are not "high probability of success"
  double heading_weight_mm_per_rad = 1000;  // 1 rad of heading error costs as much as 1 m of position error

  std::string validation_error() const;  // empty when valid
};

struct PlanStep {
  FieldColor color = FieldColor::Yellow;
  int cell = -1;                     // the FM cell of the target
  world::Pose2D target;              // where the robot is sent to learn `color`
  double success_probability = 0;    // of this step, at the actual pose
  PoseError expected_error;          // accumulated, on arriving at the target
};

struct Plan {
  std::vector<PlanStep> steps;
  double success_probability = 0;  // product over the steps
  double cost = 0;                 // of the final accumulated error
};

// Where a plan begins: the start pose, nothing planned learned yet; or, to replan after a step failed, the pose
// the robot then believes it stands at, the colors it has learned and the steps tried and failed so far. A plan
// from it orders the planned colors not known, from zero error (the robot has just looked around), and sends the
// robot to no failed step's cell for that step's color: the FM's statistics cannot know that a bag or a robot
// hides that color's bands from there today.
struct PlanStart {
  PlanStart(const world::Pose2D& start) : pose(start) {}  // NOLINT(google-explicit-constructor): the first plan
  PlanStart(const world::Pose2D& believed, ColorSet learned, std::vector<std::pair<world::Pose2D, FieldColor>> tried)
      : pose(believed), known(learned), failed(std::move(tried)) {}

  // Whether a plan may learn `color` in `cell`.
  bool allows(int cell, FieldColor color, const PoseGrid& grid) const;
  // The planned colors still to learn, in kPlannedColors' order.
  std::vector<FieldColor> unknown_planned() const;

  world::Pose2D pose;
  ColorSet known = kKnownBeforeMoving;
  std::vector<std::pair<world::Pose2D, FieldColor>> failed;  // (target, color)
};

// What is known and expected after some steps of a path.
struct PathState {
  world::Pose2D believed;  // where the robot believes it stands: the last target, or the start
  PoseError error;         // accumulated expected error
  double probability = 1;  // product of the steps' success probabilities so far
  ColorSet known = kKnownBeforeMoving;
};

class PathEvaluator {
 public:
  // Keeps references: the models must outlive the evaluator.
  PathEvaluator(const FeasibilityModel& feasibility, const MotionErrorModel& motion_error, const PathOptions& options);

  // Not thread-safe: the evaluation keeps the routes it has walked.
  PathState start(const PlanStart& from) const { return {from.pose, {}, 1.0, from.known}; }
  // The state after moving from `from` to `target` and learning `color` there; `step_probability` receives the
  // step's own success probability when not null.
  PathState step(const PathState& from, const world::Pose2D& target, FieldColor color,
                 double* step_probability = nullptr) const;
  double cost(const PoseError& error) const;
  const PathOptions& options() const { return options_; }
  const FeasibilityModel& feasibility() const { return feasibility_; }

  // Evaluates a whole path of (target, color) steps from the start.
  Plan evaluate(const PlanStart& from, const std::vector<std::pair<world::Pose2D, FieldColor>>& steps) const;

 private:
  // The router's waypoints from `from` to `to`, kept by the two positions to the millimetre.
  const std::vector<Eigen::Vector2d>& waypoints(const world::Pose2D& from, const world::Pose2D& to) const;

  const FeasibilityModel& feasibility_;
  const MotionErrorModel& motion_error_;
  PathOptions options_;
  mutable std::map<std::array<long, 4>, std::vector<Eigen::Vector2d>> routes_;
};

}  // namespace autocolor::planning
