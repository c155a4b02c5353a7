#include "core/planning/path_evaluation.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/planning/default_field.hpp"
#include "tests/planning/synthetic_moves.hpp"

namespace autocolor::planning {
namespace {

const PoseGrid kGrid = PoseGrid::over_play_area();

TEST(PathEvaluation, AMoveAroundAWallAddsUpTheErrorsOfItsLegs) {
  const MotionErrorModel mem = MotionErrorModel::train(test::synthetic_moves(1000, 0.1, 5));
  const FeasibilityModel fm = FeasibilityModel::build(test::walled_default_field(), kGrid);
  const PathEvaluator evaluator(fm, mem, {});
  const world::Pose2D start{-1500, 100, 0}, target{1500, -100, std::numbers::pi / 2};

  const std::vector<Eigen::Vector2d> way = fm.router().waypoints(start.position(), target.position());
  ASSERT_GE(way.size(), 3u);  // around one end of the wall: two corners, then the target
  double x2 = 0, y2 = 0, theta2 = 0;
  world::Pose2D at = start;
  for (const world::Pose2D& end : world::leg_ends(way, target)) {
    const PoseError leg = mem.predict(world::between(end, at), kKnownBeforeMoving);
    x2 += leg.x_mm * leg.x_mm;
    y2 += leg.y_mm * leg.y_mm;
    theta2 += leg.theta_rad * leg.theta_rad;
    at = end;
  }
  const PathState moved = evaluator.step(evaluator.start(start), target, FieldColor::Yellow);
  EXPECT_NEAR(moved.error.x_mm, std::sqrt(x2), 1e-9);
  EXPECT_NEAR(moved.error.y_mm, std::sqrt(y2), 1e-9);
  EXPECT_NEAR(moved.error.theta_rad, std::sqrt(theta2), 1e-12);

  // Without the wall the same move is one leg.
  const FeasibilityModel open = FeasibilityModel::build(test::default_field(), kGrid);
  const PathEvaluator straight(open, mem, {});
  const PoseError direct = mem.predict(world::between(target, start), kKnownBeforeMoving);
  EXPECT_NEAR(straight.step(straight.start(start), target, FieldColor::Yellow).error.x_mm, direct.x_mm, 1e-9);
}

TEST(PathEvaluation, TheFeasibilityModelRulesOutCellsTheBodyCannotStandOn) {
  const FeasibilityModel walled = FeasibilityModel::build(test::walled_default_field(), kGrid);
  const FeasibilityModel open = FeasibilityModel::build(test::default_field(), kGrid);
  int inside = 0;
  for (int cell = 0; cell < kGrid.size(); ++cell) {
    const Eigen::Vector2d centre = kGrid.centre(cell).position();
    if (walled.router().can_stand(centre)) continue;
    ++inside;
    for (FieldColor color : kPlannedColors) {
      EXPECT_FALSE(walled.geometrically_feasible(cell, color, kKnownBeforeMoving)) << "cell " << cell;
      EXPECT_EQ(walled.probability(cell, color, kKnownBeforeMoving), 0) << "cell " << cell;
    }
  }
  EXPECT_GT(inside, 0);  // cells centred within 150 mm of the wall (x 90..700, y -200..600)
  int open_feasible = 0;
  for (int cell = 0; cell < kGrid.size(); ++cell)
    if (!walled.router().can_stand(kGrid.centre(cell).position()))
      open_feasible += open.geometrically_feasible(cell, FieldColor::Yellow, kKnownBeforeMoving);
  EXPECT_GT(open_feasible, 0);  // the same cells were feasible without it
}

}  // namespace
}  // namespace autocolor::planning
