#include "core/planning/feasibility_model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/planning/default_field.hpp"

namespace autocolor::planning {
namespace {

using world::deg_to_rad;

const world::FieldStructure kField = test::default_field();
const PoseGrid kGrid = PoseGrid::over_play_area();

const FeasibilityModel& geometric_model() {
  static const FeasibilityModel model = FeasibilityModel::build(kField, kGrid);
  return model;
}

TEST(FeasibilityModel, GeometryAloneLeavesYellowAndBlueButNoPinkAtFirst) {
  const FeasibilityModel& model = geometric_model();
  EXPECT_TRUE(model.feasible_cells(FieldColor::Pink, kKnownBeforeMoving).empty());
  EXPECT_FALSE(model.feasible_cells(FieldColor::Yellow, kKnownBeforeMoving).empty());
  EXPECT_FALSE(model.feasible_cells(FieldColor::Blue, kKnownBeforeMoving).empty());
  EXPECT_FALSE(model.feasible_cells(FieldColor::Pink, kKnownBeforeMoving.with(FieldColor::Yellow)).empty());
  EXPECT_FALSE(model.feasible_cells(FieldColor::Pink, kKnownBeforeMoving.with(FieldColor::Blue)).empty());
  // The check removes most cells: a narrow camera sees a given color from a minority of poses.
  EXPECT_LT(model.feasible_cells(FieldColor::Yellow, kKnownBeforeMoving).size(), kGrid.size() / 3u);
  // Knowing pink adds the yellow bands of the beacons: never fewer cells.
  EXPECT_GE(model.feasible_cells(FieldColor::Yellow, kKnownBeforeMoving.with(FieldColor::Pink)).size(),
            model.feasible_cells(FieldColor::Yellow, kKnownBeforeMoving).size());
}

TEST(FeasibilityModel, CellFacingTheGoalFromMidfieldIsFeasibleAndFacingAwayIsNot) {
  const FeasibilityModel& model = geometric_model();
  const FeasibilityOptions defaults;
  // Centre cell (4, 3) lies at (0, 300); heading cell 0 faces +x, the yellow goal.
  const int facing_yellow = kGrid.flat({4, 3, 0}), facing_blue = kGrid.flat({4, 3, 6});
  EXPECT_TRUE(model.geometrically_feasible(facing_yellow, FieldColor::Yellow, kKnownBeforeMoving));
  EXPECT_DOUBLE_EQ(model.probability(facing_yellow, FieldColor::Yellow, kKnownBeforeMoving), defaults.prior_success);
  EXPECT_FALSE(model.geometrically_feasible(facing_blue, FieldColor::Yellow, kKnownBeforeMoving));
  EXPECT_EQ(model.probability(facing_blue, FieldColor::Yellow, kKnownBeforeMoving), 0);
  EXPECT_TRUE(model.geometrically_feasible(facing_blue, FieldColor::Blue, kKnownBeforeMoving));
  // Cell (4, 5) at (0, 1500) facing +y (heading cell 3) sees no object at all.
  const int facing_side = kGrid.flat({4, 5, 3});
  for (FieldColor color : kPlannedColors)
    for (int subset = 0; subset < kPlannedSubsetCount; ++subset)
      EXPECT_FALSE(model.geometrically_feasible(facing_side, color, known_from_planned_subset(subset)));
}

TEST(FeasibilityModel, CountsMoveProbabilitiesFromThePriorTowardsTheSuccessRate) {
  FeasibilityCounts counts(kGrid);
  const int cell = kGrid.flat({4, 3, 0});
  const world::Pose2D pose = kGrid.centre(cell);
  for (int i = 0; i < 200; ++i) counts.record(pose, FieldColor::Yellow, kKnownBeforeMoving, i % 4 == 0);  // 25%
  FeasibilityOptions no_smoothing;
  no_smoothing.smoothing = {.sigma_cells = 1, .radius_cells = 0};
  const FeasibilityModel model = FeasibilityModel::build(kField, kGrid, no_smoothing, counts);
  // (50 + 2 · 0.9) / (200 + 2)
  EXPECT_NEAR(model.probability(cell, FieldColor::Yellow, kKnownBeforeMoving), (50 + 1.8) / 202, 1e-12);
  // Smoothing spreads the counts but keeps the cell near its rate: neighbours carry the same 25%.
  const FeasibilityModel smoothed = FeasibilityModel::build(kField, kGrid, {}, counts);
  EXPECT_LT(smoothed.probability(cell, FieldColor::Yellow, kKnownBeforeMoving), 0.3);
  // Counts never make a geometrically infeasible cell feasible.
  FeasibilityCounts wrong(kGrid);
  const int blind = kGrid.flat({4, 5, 3});
  for (int i = 0; i < 10; ++i) wrong.record(kGrid.centre(blind), FieldColor::Yellow, kKnownBeforeMoving, true);
  EXPECT_EQ(FeasibilityModel::build(kField, kGrid, {}, wrong).probability(blind, FieldColor::Yellow, kKnownBeforeMoving), 0);
}

TEST(FeasibilityCounts, WriteReadRoundTripAndErrors) {
  FeasibilityCounts counts(kGrid);
  counts.record({100, 200, 0.3}, FieldColor::Pink, kKnownBeforeMoving.with(FieldColor::Blue), true);
  counts.record({100, 200, 0.3}, FieldColor::Pink, kKnownBeforeMoving.with(FieldColor::Blue), false);
  const FeasibilityCounts restored = FeasibilityCounts::read(counts.write());
  EXPECT_EQ(restored.write(), counts.write());
  const int cell = kGrid.cell_of({100, 200, 0.3});
  EXPECT_EQ(restored.attempts(cell, FieldColor::Pink, kKnownBeforeMoving.with(FieldColor::Blue)), 2);
  EXPECT_EQ(restored.successes(cell, FieldColor::Pink, kKnownBeforeMoving.with(FieldColor::Blue)), 1);
  EXPECT_THAT([] { FeasibilityCounts::read("%YAML:1.0\n---\nformat: autocolor-feasibility-counts\nformat_version: 9\n"); },
              testing::ThrowsMessage<FeasibilityModelError>(testing::HasSubstr("format_version")));
  EXPECT_THAT([&] { FeasibilityModel::build(kField, PoseGrid(3, 4, 4, 1800, 900), {}, counts); },
              testing::ThrowsMessage<FeasibilityModelError>(testing::HasSubstr("grid")));
  EXPECT_THROW(counts.record({}, FieldColor::Green, kKnownBeforeMoving, true), FeasibilityModelError);
}

}  // namespace
}  // namespace autocolor::planning
