#pragma once
// A robot walking a scripted route with a scanning head, seen by the filter only through noisy odometry and
// noisy landmark observations generated from the true pose (the noise model the filter assumes, or worse).

#include <cmath>
#include <random>
#include <vector>

#include "core/localization/particle_filter.hpp"
#include "core/world/field.hpp"
#include "core/world/pose.hpp"

namespace autocolor::localization::test {

struct ObservationModel {
  double range_relative_sd = 0.05;
  double bearing_sd_rad = 0.03;
  double half_fov_rad = world::deg_to_rad(28.45);
  double max_range_mm = 5000;
  double detection_probability = 0.9;
};

// Landmarks inside the camera's horizontal field of view for a head pan, with multiplicative range noise.
inline std::vector<LandmarkObservation> observe(const std::vector<Eigen::Vector2d>& landmarks, const world::Pose2D& truth,
                                                double pan, const ObservationModel& model, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0, 1);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<LandmarkObservation> seen;
  for (const Eigen::Vector2d& landmark : landmarks) {
    const world::RangeBearing rb = world::range_bearing(truth, landmark);
    if (std::abs(world::normalize_angle(rb.bearing - pan)) > model.half_fov_rad || rb.range > model.max_range_mm) continue;
    if (unit(rng) > model.detection_probability) continue;
    seen.push_back({landmark, rb.range * (1 + model.range_relative_sd * normal(rng)),
                    rb.bearing + model.bearing_sd_rad * normal(rng)});
  }
  return seen;
}

inline std::vector<Eigen::Vector2d> landmark_positions(const world::FieldStructure& field) {
  std::vector<Eigen::Vector2d> positions;
  for (const world::FieldObject& object : field.objects)
    if (object.is_landmark) positions.push_back(object.position);
  return positions;
}

// One frame of a walk: the commanded step (what odometry reports) and the step the legs really made.
struct Step {
  world::Pose2D odometry;
  world::Pose2D truth_after;
  double pan = 0;
};

// Walks through `waypoints` at `speed_mm` a frame, turning on the spot towards each first; the legs' real step
// differs from the odometry by noise proportional to the motion (slip).
inline std::vector<Step> scripted_walk(const world::Pose2D& start, const std::vector<Eigen::Vector2d>& waypoints,
                                       std::mt19937_64& rng, double speed_mm = 8, double slip = 0.05) {
  std::normal_distribution<double> normal(0, 1);
  std::vector<Step> steps;
  world::Pose2D truth = start;
  int frame = 0;
  auto head_pan = [&frame] { return 1.3 * std::sin(2 * std::numbers::pi * frame / 90.0); };
  for (const Eigen::Vector2d& target : waypoints) {
    for (int guard = 0; guard < 5000; ++guard, ++frame) {
      const world::RangeBearing rb = world::range_bearing(truth, target);
      if (rb.range < speed_mm) break;
      world::Pose2D command;
      if (std::abs(rb.bearing) > 0.1) command = {0, 0, std::copysign(std::min(0.05, std::abs(rb.bearing)), rb.bearing)};
      else command = {std::min(speed_mm, rb.range), 0, 0.5 * rb.bearing};
      const double size = std::hypot(command.x, command.y);
      const world::Pose2D real{command.x + slip * size * normal(rng), command.y + slip * size * normal(rng),
                               command.theta + slip * std::abs(command.theta) * normal(rng) + 0.0005 * size * normal(rng)};
      truth = world::compose(truth, real);
      steps.push_back({command, truth, head_pan()});
    }
  }
  return steps;
}

}  // namespace autocolor::localization::test
