#include "core/planning/pose_grid.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace autocolor::planning {

PoseGrid::PoseGrid(int nx, int ny, int ntheta, double cell_x_mm, double cell_y_mm)
    : nx_(nx), ny_(ny), ntheta_(ntheta), cell_x_mm_(cell_x_mm), cell_y_mm_(cell_y_mm) {
  assert(nx > 0 && ny > 0 && ntheta > 0 && cell_x_mm > 0 && cell_y_mm > 0);
}

PoseGrid PoseGrid::over_play_area(double play_length_mm, double play_width_mm) {
  constexpr double kCellMm = 600;
  return PoseGrid(std::max(1, static_cast<int>(std::lround(play_length_mm / kCellMm))),
                  std::max(1, static_cast<int>(std::lround(play_width_mm / kCellMm))), 12, kCellMm, kCellMm);
}

double PoseGrid::cell_theta_rad() const { return 2.0 * std::numbers::pi / ntheta_; }

CellIndex PoseGrid::unflat(int index) const {
  assert(index >= 0 && index < size());
  return {index / (ny_ * ntheta_), (index / ntheta_) % ny_, index % ntheta_};
}

world::Pose2D PoseGrid::centre(int index) const {
  const CellIndex cell = unflat(index);
  return {(cell.ix + 0.5 - 0.5 * nx_) * cell_x_mm_, (cell.iy + 0.5 - 0.5 * ny_) * cell_y_mm_,
          world::normalize_angle(cell.itheta * cell_theta_rad())};
}

int PoseGrid::cell_of(const world::Pose2D& pose) const {
  const int ix = std::clamp(static_cast<int>(std::floor(pose.x / cell_x_mm_ + 0.5 * nx_)), 0, nx_ - 1);
  const int iy = std::clamp(static_cast<int>(std::floor(pose.y / cell_y_mm_ + 0.5 * ny_)), 0, ny_ - 1);
  const int itheta = static_cast<int>(std::lround(pose.theta / cell_theta_rad())) % ntheta_;
  return flat({ix, iy, (itheta + ntheta_) % ntheta_});
}

std::string PoseGrid::describe(int index) const {
  const CellIndex cell = unflat(index);
  char text[48];  // not "(" + std::to_string(…): GCC 12 warns falsely of an overlapping memcpy there (-Wrestrict)
  std::snprintf(text, sizeof text, "(%d, %d, %d)", cell.ix, cell.iy, cell.itheta);
  return text;
}

}  // namespace autocolor::planning
