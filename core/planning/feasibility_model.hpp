#pragma once
// The statistical feasibility model (FM, paper eq. 8): for each pose cell, each set of planned colors already
// known and each planned color, the probability of learning that color there.
//
// The geometric check (learnability.hpp) at each cell's centre removes the cells from which no band offering the
// color is seen well: their probability is 0 whatever was counted. The other cells start from a prior success
// rate and move towards the rate counted during training:
//     p = (s̃ + prior_attempts · prior_success) / (ã + prior_attempts)
// with s̃, ã the Gaussian-smoothed success and attempt counts (cell_smoothing.hpp). Without any counts p is
// prior_success in every geometrically feasible cell: the geometric constraints alone give usable plans.
// The scanned colors (green, white) are taken as known: they are learned before any move.
// A cell whose centre the body cannot stand on (inside or against one of the field's objects) is feasible for
// nothing. The model keeps the router that says so, and that the path evaluation walks between cells by.

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/planning/cell_smoothing.hpp"
#include "core/planning/color_set.hpp"
#include "core/planning/learnability.hpp"
#include "core/planning/pose_grid.hpp"
#include "core/world/field.hpp"
#include "core/world/route.hpp"

namespace autocolor::planning {

class FeasibilityModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Learning attempts counted during the training phase, per cell × known subset × planned color.
class FeasibilityCounts {
 public:
  static constexpr int kFormatVersion = 1;

  explicit FeasibilityCounts(const PoseGrid& grid);

  // An attempt to learn `color` (one of kPlannedColors) at `pose`, knowing `known`.
  void record(const world::Pose2D& pose, FieldColor color, ColorSet known, bool success);
  double successes(int cell, FieldColor color, ColorSet known) const;
  double attempts(int cell, FieldColor color, ColorSet known) const;
  double total_attempts() const;
  const PoseGrid& grid() const { return grid_; }

  // cv::FileStorage YAML text; read() gives back the same counts. Throws FeasibilityModelError.
  std::string write() const;
  static FeasibilityCounts read(const std::string& bytes);

 private:
  friend class FeasibilityModel;
  int slot(int cell, FieldColor color, ColorSet known) const;

  PoseGrid grid_;
  std::vector<double> successes_, attempts_;  // slot order: ((cell · subsets) + subset) · colors + color
};

struct FeasibilityOptions {
  ViewOptions view;
  SmoothingOptions smoothing;
  double prior_success = 0.9;  // success rate assumed where the geometric check passes and nothing was counted
  double prior_attempts = 2;   // how many counted attempts the prior weighs
  world::RouteOptions route;

  std::string validation_error() const;  // empty when valid
};

class FeasibilityModel {
 public:
  // The geometric check over `grid` for the field, and the counts if any (their grid must match).
  // Throws FeasibilityModelError for invalid options or mismatched counts.
  static FeasibilityModel build(const world::FieldStructure& field, const PoseGrid& grid,
                                const FeasibilityOptions& options = {},
                                const std::optional<FeasibilityCounts>& counts = std::nullopt);

  const PoseGrid& grid() const { return grid_; }
  const world::Router& router() const { return router_; }
  // Probability of learning `color` (one of kPlannedColors) in `cell` when `known` is known.
  double probability(int cell, FieldColor color, ColorSet known) const {
    return probability_[static_cast<std::size_t>(slot(cell, color, known))];
  }
  bool geometrically_feasible(int cell, FieldColor color, ColorSet known) const {
    return feasible_[static_cast<std::size_t>(slot(cell, color, known))] != 0;
  }
  // Cells with a nonzero probability for (color, known), in increasing cell order.
  const std::vector<int>& feasible_cells(FieldColor color, ColorSet known) const;

 private:
  FeasibilityModel(const PoseGrid& grid, world::Router router) : grid_(grid), router_(std::move(router)) {}
  int slot(int cell, FieldColor color, ColorSet known) const {
    return (cell * kPlannedSubsetCount + planned_subset_index(known)) * static_cast<int>(kPlannedColors.size()) +
           planned_index(color);
  }

  PoseGrid grid_;
  world::Router router_;
  std::vector<char> feasible_;
  std::vector<double> probability_;
  std::vector<std::vector<int>> feasible_cells_;  // per subset · colors + color
};

}  // namespace autocolor::planning
