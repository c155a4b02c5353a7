#include "core/localization/line_map.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/localization/particle_filter.hpp"
#include "tests/localization/simulated_walk.hpp"
#include "tests/support/label_scene.hpp"

namespace autocolor::localization {
namespace {

TEST(LineMap, DistancesMatchTheLinesGeometryWithinHalfACell) {
  const world::FieldStructure field = autocolor::test::legged_league_field();
  const LineMap map(field, 20);
  ASSERT_FALSE(map.empty());
  const double hx = 0.5 * field.play_length_mm, hy = 0.5 * field.play_width_mm;
  const double radius = field.line_circles.at(0).radius_mm;
  // Beside the centre line, well away from the circle and the other lines.
  EXPECT_NEAR(map.distance_mm(0.5 * radius + 10, -0.5 * hy), 0.5 * radius + 10, 15);
  // Inside the centre circle on the x axis: the centre line is nearer than the circle when x < r / 2.
  EXPECT_NEAR(map.distance_mm(40, 0), 40, 15);
  // Outside the boundary line, beyond the carpet's margin: the distance keeps growing.
  EXPECT_NEAR(map.distance_mm(0, -hy - 300), 300, 15);
  EXPECT_NEAR(map.distance_mm(hx + 1000, 0), 1000, 30);
  EXPECT_TRUE(LineMap(world::FieldStructure{}).empty());
}

// Points on the lines seen from `truth` in a 56.9° cone 0.45–2.5 m ahead, in the robot frame, with noise.
std::vector<Eigen::Vector2d> seen_line_points(const world::FieldStructure& field, const world::Pose2D& truth,
                                              std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0, 20);
  std::vector<Eigen::Vector2d> seen;
  auto look = [&](const Eigen::Vector2d& point) {
    const world::RangeBearing rb = world::range_bearing(truth, point);
    if (rb.range < 450 || rb.range > 2500 || std::abs(rb.bearing) > world::deg_to_rad(28.45)) return;
    seen.emplace_back(rb.range * std::cos(rb.bearing) + noise(rng), rb.range * std::sin(rb.bearing) + noise(rng));
  };
  for (const world::LineSegment& segment : field.line_segments)
    for (double t = 0; t <= 1; t += 50 / std::max(50.0, (segment.to - segment.from).norm()))
      look(segment.from + t * (segment.to - segment.from));
  for (const world::LineCircle& circle : field.line_circles)
    for (double a = 0; a < 2 * std::numbers::pi; a += 0.2)
      look(circle.centre + circle.radius_mm * Eigen::Vector2d(std::cos(a), std::sin(a)));
  return seen;
}

double mean_position_error(bool with_lines) {
  const world::FieldStructure field = autocolor::test::legged_league_field();
  const LineMap map(field);
  std::mt19937_64 world_rng(5), filter_rng(6);
  const world::Pose2D start{-1800, -900, 0};
  const auto steps = test::scripted_walk(start, {{1500, -900}, {1500, 900}, {-1500, 900}, {0, 0}}, world_rng, 8, 0.15);
  ParticleFilter filter;
  filter.reset(start, {20, 20, 0.02}, filter_rng);
  double sum = 0;
  for (const test::Step& step : steps) {
    filter.predict(step.odometry, filter_rng);
    if (with_lines) filter.update_lines(seen_line_points(field, step.truth_after, world_rng), map, filter_rng);
    const world::Pose2D estimate = filter.estimate().mean;
    sum += std::hypot(estimate.x - step.truth_after.x, estimate.y - step.truth_after.y);
  }
  return sum / static_cast<double>(steps.size());
}

TEST(ParticleFilter, LinePointsBoundTheErrorOfAWalkWithoutLandmarks) {
  // Legs slipping 15% of each step: by odometry alone the error grows with the 9 m walked; the lines hold it.
  const double odometry_only = mean_position_error(false), with_lines = mean_position_error(true);
  std::printf("mean position error: odometry only %.0f mm, with line points %.0f mm\n", odometry_only, with_lines);
  EXPECT_LT(with_lines, 100);
  EXPECT_LT(with_lines, 0.5 * odometry_only);
}

// One frame of line points from a camera the gait has shaken: all of them turned 3° about the robot, as a frame's
// shared tilt moves them together. The filter, a cloud about the truth, is pulled towards that turn; with the
// shake's range² noise the far points weigh less, and it is pulled less.
double heading_pull(double shake_sd_per_mm2) {
  const world::FieldStructure field = autocolor::test::legged_league_field();
  const LineMap map(field);
  const world::Pose2D truth{-600, -300, 0.4};
  std::mt19937_64 world_rng(5), filter_rng(6);
  std::vector<Eigen::Vector2d> points = seen_line_points(field, truth, world_rng);
  const Eigen::Rotation2Dd shaken(world::deg_to_rad(3));
  for (Eigen::Vector2d& point : points) point = shaken * point;
  ParticleFilter filter;
  filter.reset(truth, {60, 60, world::deg_to_rad(4)}, filter_rng);
  const double before = filter.estimate().mean.theta;
  filter.update_lines(points, map, filter_rng, shake_sd_per_mm2);
  return filter.estimate().mean.theta - before;
}

TEST(ParticleFilter, TheShakesNoiseWeakensThePullOfAFrameTurnedAsAWhole) {
  const double standing = heading_pull(0), shaken = heading_pull(0.000125);
  std::printf("heading pulled by a frame turned 3 deg: %.2f deg weighed as standing, %.2f deg with the shake\n",
              world::rad_to_deg(standing), world::rad_to_deg(shaken));
  // Points turned +3° fit a heading 3° less. Measured -0.41° and -0.22° (a single update of a 4° cloud).
  EXPECT_LT(standing, world::deg_to_rad(-0.25));
  EXPECT_LT(shaken, 0);
  EXPECT_LT(std::abs(shaken), 0.75 * std::abs(standing));
}

}  // namespace
}  // namespace autocolor::localization
