#pragma once
// The planner's training phase on the simulated ERS-7 (Algorithm 2, lines 1-3): the robot walks between random
// target poses (around the field's objects, each leg one move) while two particle filters run, one given every
// landmark (all colors known: the reference) and one given only the landmarks whose colors are all in a random
// subset. Each move yields a MoveSample (the commanded move, the subset, the subset filter's error against the
// reference at the end) and, for each planned color outside the subset, one learning attempt counted in the FM's
// cell of the true pose.
//
// Both filters also see the painted lines (as learning::KnownColorTracker does) when their colors are known:
// the reference always, the subset filter when the subset holds green and white.
//
// Simplifications, on purpose: the legs are the simulator's (LeggedMotion: slip, drift, scuffing), but
// landmark and line observations come from the true pose with noise instead of rendered frames through the
// vision pipeline, which keeps 2000 moves to seconds. An attempt succeeds when the band is usable from the true
// pose, offered by the structure rule, and the band's box projected from the believed pose overlaps the true
// box by at least `min_attempt_overlap` (pose error misplaces the sampled region).

#include <cstddef>
#include <random>
#include <vector>

#include "core/localization/particle_filter.hpp"
#include "core/planning/feasibility_model.hpp"
#include "core/planning/motion_error_model.hpp"
#include "core/world/route.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/legged_motion.hpp"

namespace autocolor::planner_training {

struct TrainingPhaseOptions {
  std::size_t moves = 2000;
  double frame_period_s = 1.0 / 30;
  int frames_per_update = 3;        // the filters run at 10 Hz
  double max_move_s = 40;           // a walk still going after this is cut short
  std::size_t particles = 300;
  double range_noise_relative = 0.08, bearing_noise_rad = 0.05;
  // Line points: every `line_point_spacing_mm` along the lines, seen between these ranges within the field of
  // view; each frame's points share one camera pitch error (a ground point at range r moves by r² / height ·
  // pitch) on top of their own noise.
  double line_point_spacing_mm = 50;
  double min_line_range_mm = 450, max_line_range_mm = 2500;
  double line_pitch_sd_rad = 0.02, line_point_sd_mm = 15, camera_height_mm = 260;
  double min_attempt_overlap = 0.5;  // intersection over union of the true and believed band boxes
  planning::ViewOptions view;
  sim::GaitOptions gait;
  world::RouteOptions route;
};

struct TrainingPhaseResult {
  std::vector<planning::MoveSample> moves;
  planning::FeasibilityCounts counts;
  double robot_seconds = 0;  // simulated walking time
};

// Runs the phase on the scenario's field from its first start pose. Deterministic for a given generator state.
TrainingPhaseResult run_training_phase(const scenario::Scenario& scenario, const planning::PoseGrid& grid,
                                       const TrainingPhaseOptions& options, std::mt19937_64& rng);

}  // namespace autocolor::planner_training
