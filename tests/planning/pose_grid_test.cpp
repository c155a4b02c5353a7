#include "core/planning/pose_grid.hpp"

#include <gtest/gtest.h>

namespace autocolor::planning {
namespace {

TEST(PoseGrid, PlayAreaGridIsNineBySixByTwelve) {
  const PoseGrid grid = PoseGrid::over_play_area();
  EXPECT_EQ(grid.nx(), 9);
  EXPECT_EQ(grid.ny(), 6);
  EXPECT_EQ(grid.ntheta(), 12);
  EXPECT_EQ(grid.size(), 648);
  EXPECT_NEAR(grid.cell_theta_rad(), world::deg_to_rad(30), 1e-12);
  const world::Pose2D corner = grid.centre(grid.flat({0, 0, 0}));
  EXPECT_DOUBLE_EQ(corner.x, -2400);
  EXPECT_DOUBLE_EQ(corner.y, -1500);
  EXPECT_DOUBLE_EQ(corner.theta, 0);
}

TEST(PoseGrid, EveryCentreMapsBackToItsCellAndOutsidePosesClamp) {
  const PoseGrid grid = PoseGrid::over_play_area();
  for (int cell = 0; cell < grid.size(); ++cell) ASSERT_EQ(grid.cell_of(grid.centre(cell)), cell) << grid.describe(cell);
  // Heading cells are centred on multiples of 30°: 14° is cell 0, 16° cell 1, -16° cell 11.
  EXPECT_EQ(grid.unflat(grid.cell_of({0, 0, world::deg_to_rad(14)})).itheta, 0);
  EXPECT_EQ(grid.unflat(grid.cell_of({0, 0, world::deg_to_rad(16)})).itheta, 1);
  EXPECT_EQ(grid.unflat(grid.cell_of({0, 0, world::deg_to_rad(-16)})).itheta, 11);
  EXPECT_EQ(grid.unflat(grid.cell_of({2950, -1990, 0})), (CellIndex{8, 0, 0}));
}

}  // namespace
}  // namespace autocolor::planning
