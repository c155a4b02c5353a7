#include "server/cli/experiments/localize_experiment.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "core/agent/corrected_robot.hpp"
#include "core/vision/pipeline.hpp"
#include "robot/sim/simulated_robot.hpp"

namespace autocolor::experiments {

std::string LocalizeExperimentOptions::validation_error() const {
  if (trials < 1) return "trials must be at least 1, got " + std::to_string(trials);
  if (poses < 1) return "poses must be at least 1, got " + std::to_string(poses);
  if (!(standstill_s >= 0)) return "standstill_s must be >= 0";
  if (!(target_margin_mm >= 0)) return "target_margin_mm must be >= 0";
  if (const std::string error = navigation.validation_error(); !error.empty()) return "navigation: " + error;
  std::string error;
  if (!localizer.filter.is_valid(&error)) return "filter: " + error;
  return {};
}

MeanSd mean_sd(const std::vector<double>& values) {
  MeanSd result;
  if (values.empty()) return result;
  for (double v : values) result.mean += v;
  result.mean /= static_cast<double>(values.size());
  if (values.size() < 2) return result;
  double squares = 0;
  for (double v : values) squares += (v - result.mean) * (v - result.mean);
  result.sd = std::sqrt(squares / static_cast<double>(values.size() - 1));
  return result;
}

LocalizeExperimentResult run_localize_experiment(const scenario::Scenario& scenario, const color::ColorMap& map,
                                                 const LocalizeExperimentOptions& options) {
  if (const std::string error = options.validation_error(); !error.empty())
    throw std::invalid_argument("localize experiment: " + error);
  if (!vision::labels_follow_field_colors(map))
    throw std::invalid_argument("the color map's labels are not the field colors (green, white, pink, ...) in order");
  const double half_x = 0.5 * scenario.field.play_length_mm - options.target_margin_mm;
  const double half_y = 0.5 * scenario.field.play_width_mm - options.target_margin_mm;
  if (!(half_x > 0 && half_y > 0)) throw std::invalid_argument("localize experiment: target_margin_mm leaves no field");

  std::mt19937_64 master(options.seed);
  std::uniform_real_distribution<double> x(-half_x, half_x), y(-half_y, half_y),
      heading(-std::numbers::pi, std::numbers::pi);
  LocalizeExperimentResult result;
  std::vector<double> x_cm, y_cm, theta_deg;
  for (int trial = 0; trial < options.trials; ++trial) {
    sim::SimulatedRobotOptions robot_options;
    robot_options.start_pose_index = static_cast<std::size_t>(trial) % scenario.start_poses.size();
    robot_options.seed = master();
    std::mt19937_64 filter_rng(master());
    sim::SimulatedRobot robot(scenario, robot_options);
    agent::VignettingCorrectedRobot camera(robot);
    if (options.vignetting)
      camera.set_correction(color::VignettingCorrection(*options.vignetting, color::CameraResponseModel({}),
                                                        {robot.describe().intrinsics.width, robot.describe().intrinsics.height}));
    agent::LocalizingRobot localizer(camera, scenario.field, options.localizer);
    localizer.start_at(scenario.start_poses[robot_options.start_pose_index], filter_rng);
    const double started_s = robot.now();
    for (int pose = 0; pose < options.poses; ++pose) {
      const world::Pose2D target{x(master), y(master), heading(master)};
      const agent::WalkResult walk = agent::walk_to(localizer, target, &map, options.navigation, filter_rng);
      const agent::WalkResult stand =
          agent::stand_and_scan(localizer, options.standstill_s, &map, options.navigation.scan, filter_rng);
      if (walk.outcome == agent::WalkOutcome::SourceEnded || stand.outcome == agent::WalkOutcome::SourceEnded)
        throw std::logic_error("the simulated robot's camera ended");  // it never does: a bug
      result.frames += walk.frames + stand.frames;
      result.timed_out += walk.outcome == agent::WalkOutcome::TimedOut;
      const PoseErrorSample sample{trial, pose, target, robot.true_pose(), localizer.believed_pose(),
                                   walk.outcome == agent::WalkOutcome::Arrived};
      x_cm.push_back(std::abs(sample.estimate.x - sample.truth.x) / 10);
      y_cm.push_back(std::abs(sample.estimate.y - sample.truth.y) / 10);
      theta_deg.push_back(std::abs(world::rad_to_deg(world::normalize_angle(sample.estimate.theta - sample.truth.theta))));
      result.samples.push_back(sample);
    }
    result.robot_seconds += robot.now() - started_s;
  }
  result.x_cm = mean_sd(x_cm);
  result.y_cm = mean_sd(y_cm);
  result.theta_deg = mean_sd(theta_deg);
  return result;
}

}  // namespace autocolor::experiments
