#pragma once
// Find-and-walk-to-object (paper §VI-B, Table III) on a localizing robot: look for the object's color with the
// head, turn when a full sweep shows nothing, walk to it along its measured range and bearing (re-planned as
// it is seen again), keep the head on it. Measurement only: no field position is needed. Time is the robot's.

#include <functional>
#include <random>

#include "core/agent/head_scan.hpp"
#include "core/agent/localizing_robot.hpp"
#include "core/color/color_map.hpp"

namespace autocolor::experiments {

struct FindObjectOptions {
  agent::HeadScan search_scan{1.2, 3.0, -0.35};
  double replan_period_s = 0.5;
  double lost_after_s = 1.0;   // not seen this long: stop and sweep the head
  double turn_after_s = 3.5;   // still not seen after a sweep: turn in place
  double turn_rad = 1.2;
  double approach_mm = 180;    // the walk ends this far before the object's measured centre
};

// Called on every step with the step; returns true to end (the caller decides "reached", e.g. by ground truth).
using StepDecision = std::function<bool(const agent::LocalizedFrame&)>;

// Runs until `done` says so or `time_limit_s` of robot time passed; `map` is read anew every frame (the
// adapter may change it inside `done`). Returns the robot time taken, or nothing on time-out.
std::optional<double> find_and_walk_to(agent::LocalizingRobot& robot, int object_index, const color::ColorMap* map,
                                       const FindObjectOptions& options, double time_limit_s, std::mt19937_64& rng,
                                       const StepDecision& done);

}  // namespace autocolor::experiments
