#pragma once
// The painted lines as the filter sees them: the distance from any field point to the nearest line's centre,
// precomputed on a grid, so that weighing a particle by the line points it sees costs one lookup a point.

#include <vector>

#include "core/world/field.hpp"

namespace autocolor::localization {

class LineMap {
 public:
  // Covers the carpet plus `margin_mm` on every side, in cells of `cell_mm`. A field without lines gives a map
  // whose distances are all +inf.
  explicit LineMap(const world::FieldStructure& field, double cell_mm = 20, double margin_mm = 400);

  // Distance (mm) from (x, y) to the nearest line centre, nearest grid cell; points beyond the grid take the
  // border cell's distance plus how far beyond they lie.
  double distance_mm(double x, double y) const;
  bool empty() const { return empty_; }

 private:
  double cell_mm_, origin_x_, origin_y_;
  int columns_, rows_;
  bool empty_;
  std::vector<float> distance_;  // row-major, rows along y
};

}  // namespace autocolor::localization
