#pragma once
// Localization accuracy with a given color map (paper §V-A2, Table I): per trial the simulated robot starts at a
// known pose and walks through random reachable poses, localizing all the way with the map and the particle
// filter; at each pose it stands and sweeps its head for a moment (the paper measured at standstill), and the
// estimate is compared with the simulator's true pose.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/agent/localizing_robot.hpp"
#include "core/agent/navigation.hpp"
#include "core/color/color_map.hpp"
#include "core/color/vignetting.hpp"
#include "robot/scenario/scenario.hpp"

namespace autocolor::experiments {

struct LocalizeExperimentOptions {
  int trials = 15;
  int poses = 10;  // per trial
  std::uint64_t seed = 1;  // of the targets, the simulator and the filter; the same seed, the same numbers
  double standstill_s = 3;  // standing and scanning at each pose before the error is taken
  double target_margin_mm = 300;  // targets keep this far inside the boundary lines
  agent::NavigationOptions navigation;
  agent::LocalizingRobotOptions localizer;
  // The camera correction the map was learned with: the robot's frames are corrected by it (none: raw frames).
  std::optional<color::Vignetting> vignetting;

  std::string validation_error() const;  // empty when valid
};

struct PoseErrorSample {
  int trial = 0, pose = 0;
  world::Pose2D target, truth, estimate;
  bool arrived = false;  // the walk ended by arriving (by the estimate), not by time
};

struct MeanSd {
  double mean = 0, sd = 0;  // sd: the sample standard deviation (n − 1)
};

struct LocalizeExperimentResult {
  std::vector<PoseErrorSample> samples;
  MeanSd x_cm, y_cm, theta_deg;  // of the absolute errors
  std::size_t frames = 0;
  double robot_seconds = 0;
  int timed_out = 0;  // walks stopped by max_walk_s
};

MeanSd mean_sd(const std::vector<double>& values);

// Throws std::invalid_argument for invalid options or a map whose labels are not the field colors.
LocalizeExperimentResult run_localize_experiment(const scenario::Scenario& scenario, const color::ColorMap& map,
                                                 const LocalizeExperimentOptions& options);

}  // namespace autocolor::experiments
