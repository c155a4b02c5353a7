#include "core/planning/cell_smoothing.hpp"

#include <cassert>
#include <cmath>
#include <string>

namespace autocolor::planning {

std::string SmoothingOptions::validation_error() const {
  if (radius_cells < 0) return "smoothing radius_cells must not be negative";
  if (radius_cells > 0 && !(sigma_cells > 0)) return "smoothing sigma_cells must be positive";
  return {};
}

namespace {

// Smooths the `count` values at base + i·stride (i < count) in place.
void smooth_strided(std::vector<double>& values, int base, int stride, int count, const SmoothingOptions& options,
                    bool wrap, std::vector<double>& scratch) {
  scratch.assign(static_cast<std::size_t>(count), 0.0);
  const int r = options.radius_cells;
  for (int source = 0; source < count; ++source) {
    const double value = values[static_cast<std::size_t>(base + source * stride)];
    if (value == 0) continue;
    double total_weight = 0;
    for (int offset = -r; offset <= r; ++offset) {
      const int target = source + offset;
      if (!wrap && (target < 0 || target >= count)) continue;
      total_weight += std::exp(-0.5 * offset * offset / (options.sigma_cells * options.sigma_cells));
    }
    for (int offset = -r; offset <= r; ++offset) {
      int target = source + offset;
      if (wrap) target = ((target % count) + count) % count;
      else if (target < 0 || target >= count) continue;
      const double weight = std::exp(-0.5 * offset * offset / (options.sigma_cells * options.sigma_cells));
      scratch[static_cast<std::size_t>(target)] += value * weight / total_weight;
    }
  }
  for (int i = 0; i < count; ++i) values[static_cast<std::size_t>(base + i * stride)] = scratch[static_cast<std::size_t>(i)];
}

}  // namespace

std::vector<double> smooth_line(const std::vector<double>& values, const SmoothingOptions& options, bool wrap) {
  std::vector<double> smoothed = values, scratch;
  if (options.radius_cells > 0 && !values.empty())
    smooth_strided(smoothed, 0, 1, static_cast<int>(values.size()), options, wrap, scratch);
  return smoothed;
}

std::vector<double> smooth_cells(const std::vector<double>& values, const PoseGrid& grid,
                                 const SmoothingOptions& options) {
  assert(static_cast<int>(values.size()) == grid.size());
  std::vector<double> smoothed = values, scratch;
  if (options.radius_cells == 0) return smoothed;
  const int nx = grid.nx(), ny = grid.ny(), nt = grid.ntheta();
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy) smooth_strided(smoothed, grid.flat({ix, iy, 0}), 1, nt, options, true, scratch);
  for (int ix = 0; ix < nx; ++ix)
    for (int it = 0; it < nt; ++it) smooth_strided(smoothed, grid.flat({ix, 0, it}), nt, ny, options, false, scratch);
  for (int iy = 0; iy < ny; ++iy)
    for (int it = 0; it < nt; ++it)
      smooth_strided(smoothed, grid.flat({0, iy, it}), ny * nt, nx, options, false, scratch);
  return smoothed;
}

}  // namespace autocolor::planning
