#pragma once
// Gaussian smoothing of per-cell counts over the pose grid (paper §V-B2: "Gaussian-smoothing is used to smooth
// out the noise"). Each cell's value is scattered over its neighbours within `radius_cells` along each axis with
// weights exp(-d² / 2σ²), normalised over the neighbours that exist: θ wraps around, x and y stop at the border.
// So the total over the grid is kept exactly (a count of attempts stays a count of attempts).

#include <string>
#include <vector>

#include "core/planning/pose_grid.hpp"

namespace autocolor::planning {

struct SmoothingOptions {
  double sigma_cells = 0.7;  // standard deviation in cells, the same along x, y and θ
  int radius_cells = 1;      // 0 turns smoothing off

  std::string validation_error() const;  // empty when valid
};

// One axis: `values` are the cells along it in order.
std::vector<double> smooth_line(const std::vector<double>& values, const SmoothingOptions& options, bool wrap);

// All three axes of the grid; `values` holds one value per cell in PoseGrid::flat order.
std::vector<double> smooth_cells(const std::vector<double>& values, const PoseGrid& grid,
                                 const SmoothingOptions& options);

}  // namespace autocolor::planning
