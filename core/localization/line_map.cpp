#include "core/localization/line_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autocolor::localization {

LineMap::LineMap(const world::FieldStructure& field, double cell_mm, double margin_mm)
    : cell_mm_(cell_mm),
      origin_x_(-0.5 * field.carpet_length_mm - margin_mm),
      origin_y_(-0.5 * field.carpet_width_mm - margin_mm),
      columns_(static_cast<int>(std::ceil((field.carpet_length_mm + 2 * margin_mm) / cell_mm)) + 1),
      rows_(static_cast<int>(std::ceil((field.carpet_width_mm + 2 * margin_mm) / cell_mm)) + 1),
      empty_(field.line_segments.empty() && field.line_circles.empty()),
      distance_(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_),
                std::numeric_limits<float>::infinity()) {
  for (int row = 0; row < rows_; ++row)
    for (int column = 0; column < columns_; ++column) {
      const Eigen::Vector2d point(origin_x_ + column * cell_mm_, origin_y_ + row * cell_mm_);
      distance_[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(column)] =
          static_cast<float>(field.distance_to_nearest_line(point));
    }
}

double LineMap::distance_mm(double x, double y) const {
  const double u = (x - origin_x_) / cell_mm_, v = (y - origin_y_) / cell_mm_;
  const double column = std::clamp(std::round(u), 0.0, static_cast<double>(columns_ - 1));
  const double row = std::clamp(std::round(v), 0.0, static_cast<double>(rows_ - 1));
  const double beyond = cell_mm_ * std::hypot(u - column > 0.5 || u - column < -0.5 ? u - column : 0.0,
                                              v - row > 0.5 || v - row < -0.5 ? v - row : 0.0);
  return distance_[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(column)] +
         beyond;
}

}  // namespace autocolor::localization
