#include "core/planning/cell_smoothing.hpp"

#include <cmath>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

namespace autocolor::planning {
namespace {

TEST(CellSmoothing, OneDimensionMatchesHandComputedWeights) {
  const SmoothingOptions options{.sigma_cells = 1.0, .radius_cells = 1};
  const double w = std::exp(-0.5);  // weight of a neighbour one cell away
  // Interior source: [w, 1, w] / (1 + 2w). Border source (no wrap): [1, w] / (1 + w).
  const std::vector<double> interior = smooth_line({0, 0, 6, 0, 0}, options, false);
  EXPECT_NEAR(interior[1], 6 * w / (1 + 2 * w), 1e-12);
  EXPECT_NEAR(interior[2], 6 / (1 + 2 * w), 1e-12);
  EXPECT_NEAR(interior[3], 6 * w / (1 + 2 * w), 1e-12);
  EXPECT_EQ(interior[0], 0);
  const std::vector<double> border = smooth_line({4, 0, 0, 0}, options, false);
  EXPECT_NEAR(border[0], 4 / (1 + w), 1e-12);
  EXPECT_NEAR(border[1], 4 * w / (1 + w), 1e-12);
  // Wrapping: the first cell's mass reaches the last cell.
  const std::vector<double> wrapped = smooth_line({4, 0, 0, 0}, options, true);
  EXPECT_NEAR(wrapped[3], 4 * w / (1 + 2 * w), 1e-12);
  EXPECT_NEAR(wrapped[0], 4 / (1 + 2 * w), 1e-12);
}

TEST(CellSmoothing, KeepsTotalMassOverTheGrid) {
  const PoseGrid grid = PoseGrid::over_play_area();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> count(0, 10);
  for (const SmoothingOptions options : {SmoothingOptions{0.7, 1}, SmoothingOptions{1.5, 3}}) {
    std::vector<double> values(static_cast<std::size_t>(grid.size()));
    for (double& v : values) v = count(rng);
    const std::vector<double> smoothed = smooth_cells(values, grid, options);
    const double before = std::accumulate(values.begin(), values.end(), 0.0);
    EXPECT_NEAR(std::accumulate(smoothed.begin(), smoothed.end(), 0.0), before, 1e-9 * before);
  }
}

TEST(CellSmoothing, SpreadsAlongHeadingAcrossTheWrap) {
  const PoseGrid grid = PoseGrid::over_play_area();
  std::vector<double> values(static_cast<std::size_t>(grid.size()), 0.0);
  values[static_cast<std::size_t>(grid.flat({4, 2, 0}))] = 1;
  const std::vector<double> smoothed = smooth_cells(values, grid, {0.7, 1});
  EXPECT_GT(smoothed[static_cast<std::size_t>(grid.flat({4, 2, 11}))], 0);
  EXPECT_DOUBLE_EQ(smoothed[static_cast<std::size_t>(grid.flat({4, 2, 11}))],
                   smoothed[static_cast<std::size_t>(grid.flat({4, 2, 1}))]);
  EXPECT_EQ(smoothed[static_cast<std::size_t>(grid.flat({4, 2, 6}))], 0);
}

}  // namespace
}  // namespace autocolor::planning
