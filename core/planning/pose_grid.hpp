#pragma once
// The planner's discretised poses (paper §VI-A): cells of 600 mm × 600 mm × 30° over the play area.
// Our field frame has x along the 5400 mm length, so the default grid is 9 (x) × 6 (y) × 12 (θ); the paper's
// "6 × 9 × 12" names the same cells with its axes swapped. Heading cell k is centred on k · 30° (cell 0 faces +x).

#include <cstddef>
#include <string>

#include "core/world/pose.hpp"

namespace autocolor::planning {

struct CellIndex {
  int ix = 0, iy = 0, itheta = 0;
  friend bool operator==(const CellIndex&, const CellIndex&) = default;
};

class PoseGrid {
 public:
  // A grid of nx × ny position cells centred on the field's centre spot, covering nx·cell_mm × ny·cell_mm.
  PoseGrid(int nx, int ny, int ntheta, double cell_x_mm, double cell_y_mm);
  // The paper's cells over a play area of the given size: 600 mm, 600 mm, 30°.
  static PoseGrid over_play_area(double play_length_mm = 5400, double play_width_mm = 3600);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int ntheta() const { return ntheta_; }
  int size() const { return nx_ * ny_ * ntheta_; }
  double cell_x_mm() const { return cell_x_mm_; }
  double cell_y_mm() const { return cell_y_mm_; }
  double cell_theta_rad() const;

  int flat(const CellIndex& cell) const { return (cell.ix * ny_ + cell.iy) * ntheta_ + cell.itheta; }
  CellIndex unflat(int index) const;
  world::Pose2D centre(int index) const;
  // The cell a pose falls in; positions beyond the grid clamp to the border cells (the robot may stand
  // between the lines and the carpet's edge).
  int cell_of(const world::Pose2D& pose) const;
  std::string describe(int index) const;  // "(ix, iy, itheta)"

 private:
  int nx_, ny_, ntheta_;
  double cell_x_mm_, cell_y_mm_;
};

}  // namespace autocolor::planning
