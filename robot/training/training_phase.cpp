#include "robot/training/training_phase.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace autocolor::planner_training {

namespace {

using planning::ColorSet;
using planning::FieldColor;

// The landmarks seen from the true pose (centre within the horizontal field of view, in range), with noise.
std::vector<localization::LandmarkObservation> observe(const world::FieldStructure& field, const world::Pose2D& truth,
                                                       const TrainingPhaseOptions& options, std::mt19937_64& rng,
                                                       std::vector<ColorSet>& colors_of_each) {
  std::vector<localization::LandmarkObservation> seen;
  colors_of_each.clear();
  std::normal_distribution<double> unit(0, 1);
  const double half_fov = 0.5 * options.view.intrinsics.horizontal_fov_rad;
  for (const world::FieldObject& object : field.objects) {
    if (!object.is_landmark) continue;
    const world::RangeBearing rb = world::range_bearing(truth, object.position);
    if (std::abs(rb.bearing) > half_fov || rb.range < options.view.min_range_mm || rb.range > options.view.max_range_mm)
      continue;
    ColorSet colors;
    for (const world::ColorBand& band : object.bands) colors = colors.with(band.color);
    seen.push_back({object.position, rb.range * (1 + options.range_noise_relative * unit(rng)),
                    rb.bearing + options.bearing_noise_rad * unit(rng), 0});
    colors_of_each.push_back(colors);
  }
  return seen;
}

// Points along the painted lines, `spacing_mm` apart.
std::vector<Eigen::Vector2d> line_samples(const world::FieldStructure& field, double spacing_mm) {
  std::vector<Eigen::Vector2d> points;
  for (const world::LineSegment& segment : field.line_segments) {
    const double length = (segment.to - segment.from).norm();
    const int count = std::max(1, static_cast<int>(length / spacing_mm));
    for (int i = 0; i <= count; ++i) points.push_back(segment.from + (segment.to - segment.from) * (double(i) / count));
  }
  for (const world::LineCircle& circle : field.line_circles) {
    const int count = std::max(8, static_cast<int>(2 * std::numbers::pi * circle.radius_mm / spacing_mm));
    for (int i = 0; i < count; ++i) {
      const double angle = 2 * std::numbers::pi * i / count;
      points.push_back(circle.centre + circle.radius_mm * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    }
  }
  return points;
}

// The line points seen from the true pose, in the robot frame, with noise.
void observe_lines(const std::vector<Eigen::Vector2d>& samples, const world::Pose2D& truth,
                   const TrainingPhaseOptions& options, std::mt19937_64& rng, std::vector<Eigen::Vector2d>& seen) {
  seen.clear();
  std::normal_distribution<double> unit(0, 1);
  const double half_fov = 0.5 * options.view.intrinsics.horizontal_fov_rad;
  const double pitch_error = options.line_pitch_sd_rad * unit(rng);
  for (const Eigen::Vector2d& point : samples) {
    const world::RangeBearing rb = world::range_bearing(truth, point);
    if (std::abs(rb.bearing) > half_fov || rb.range < options.min_line_range_mm || rb.range > options.max_line_range_mm)
      continue;
    const double range = rb.range * (1 + rb.range / options.camera_height_mm * pitch_error) +
                         options.line_point_sd_mm * unit(rng);
    const double bearing = rb.bearing + options.line_point_sd_mm / rb.range * unit(rng);
    seen.emplace_back(range * std::cos(bearing), range * std::sin(bearing));
  }
}

bool subset_of(ColorSet part, ColorSet whole) { return (part.bits() & ~whole.bits()) == 0; }

double box_overlap(const planning::BandView& a, const planning::BandView& b) {
  const Eigen::Vector2d low = a.box_min_px.cwiseMax(b.box_min_px), high = a.box_max_px.cwiseMin(b.box_max_px);
  const double intersection = std::max(0.0, high.x() - low.x()) * std::max(0.0, high.y() - low.y());
  const auto area = [](const planning::BandView& v) { return (v.box_max_px - v.box_min_px).prod(); };
  const double united = area(a) + area(b) - intersection;
  return united > 0 ? intersection / united : 0;
}

// Whether learning `color` at the true pose succeeds for a robot that believes it stands at `believed`.
bool attempt_succeeds(const world::FieldStructure& field, FieldColor color, ColorSet known, const world::Pose2D& truth,
                      const world::Pose2D& believed, const TrainingPhaseOptions& options) {
  const auto view = planning::best_learnable_view(field, color, known, truth, options.view);
  if (!view) return false;
  const planning::BandView predicted = planning::view_band(field, view->object, view->band, believed,
                                                           view->head.pan, options.view);
  return box_overlap(*view, predicted) >= options.min_attempt_overlap;
}

}  // namespace

TrainingPhaseResult run_training_phase(const scenario::Scenario& scenario, const planning::PoseGrid& grid,
                                       const TrainingPhaseOptions& options, std::mt19937_64& rng) {
  const world::FieldStructure& field = scenario.field;
  TrainingPhaseResult result{{}, planning::FeasibilityCounts(grid), 0};
  const world::Pose2D start = scenario.start_poses.at(0);
  sim::LeggedMotion legs(start, {0, 0}, options.gait, world::obstacle_footprints(field),
                        0.5 * Eigen::Vector2d(scenario.room.length_mm, scenario.room.width_mm));
  const world::Router router(field, options.route);
  localization::ParticleFilterOptions filter_options;
  filter_options.particle_count = options.particles;
  localization::ParticleFilter reference(filter_options), subset_filter(filter_options);
  const Eigen::Vector3d start_sd(20, 20, 0.02);
  reference.reset(start, start_sd, rng);

  std::uniform_real_distribution<double> along(-0.5 * field.play_length_mm, 0.5 * field.play_length_mm);
  std::uniform_real_distribution<double> across(-0.5 * field.play_width_mm, 0.5 * field.play_width_mm);
  std::uniform_real_distribution<double> heading(-std::numbers::pi, std::numbers::pi);
  std::bernoulli_distribution known_bit(0.5);
  std::vector<localization::LandmarkObservation> all_seen, subset_seen;
  std::vector<ColorSet> colors_of_each;
  const localization::LineMap line_map(field);
  const std::vector<Eigen::Vector2d> line_points = line_samples(field, options.line_point_spacing_mm);
  std::vector<Eigen::Vector2d> lines_seen;

  // Each move is one leg of a walk to a random pose the body can stand at, routed around the field's objects
  // as the session walks: the MEM learns the error of the legs the planner predicts with.
  std::optional<world::Pose2D> destination;
  for (std::size_t move = 0; move < options.moves; ++move) {
    ColorSet known;
    for (FieldColor color : planning::kLocalizationColors)
      if (known_bit(rng)) known = known.with(color);
    // The subset filter starts each move where the reference believes the robot is.
    const bool subset_sees_lines = known.contains(FieldColor::Green) && known.contains(FieldColor::White);
    const world::Pose2D believed_start = reference.estimate().mean;
    subset_filter.reset(believed_start, start_sd, rng);
    while (!destination) {
      const world::Pose2D drawn{along(rng), across(rng), heading(rng)};
      if (router.can_stand(drawn.position())) destination = drawn;
    }
    const world::Pose2D target = world::next_leg(router, believed_start, *destination);
    if (target.x == destination->x && target.y == destination->y) destination.reset();
    const world::Pose2D command = world::between(target, believed_start);
    legs.walk(command, rng);
    double elapsed = 0;
    int frame = 0;
    while (legs.walking() && elapsed < options.max_move_s) {
      legs.step(options.frame_period_s, rng);
      elapsed += options.frame_period_s;
      if (++frame % options.frames_per_update != 0) continue;
      const world::Pose2D odometry = legs.take_odometry();
      reference.predict(odometry, rng);
      subset_filter.predict(odometry, rng);
      all_seen = observe(field, legs.true_pose(), options, rng, colors_of_each);
      subset_seen.clear();
      for (std::size_t i = 0; i < all_seen.size(); ++i)
        if (subset_of(colors_of_each[i], known)) subset_seen.push_back(all_seen[i]);
      reference.update(all_seen, rng);
      subset_filter.update(subset_seen, rng);
      observe_lines(line_points, legs.true_pose(), options, rng, lines_seen);
      reference.update_lines(lines_seen, line_map, rng);
      if (subset_sees_lines) subset_filter.update_lines(lines_seen, line_map, rng);
    }
    legs.stop();
    result.robot_seconds += elapsed;

    const world::Pose2D reference_pose = reference.estimate().mean, subset_pose = subset_filter.estimate().mean;
    const world::Pose2D error = world::between(subset_pose, reference_pose);
    result.moves.push_back({command, known, {error.x, error.y, error.theta}});

    const ColorSet known_when_learning = known.with(FieldColor::Green).with(FieldColor::White);
    for (FieldColor color : planning::kPlannedColors) {
      if (known.contains(color)) continue;
      result.counts.record(legs.true_pose(), color, known_when_learning,
                           attempt_succeeds(field, color, known_when_learning, legs.true_pose(), subset_pose, options));
    }
  }
  return result;
}

}  // namespace autocolor::planner_training
