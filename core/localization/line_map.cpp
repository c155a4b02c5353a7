#include "core/localization/line_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autocolor::localization {

namespace {
double distance_to_segment(const Eigen::Vector2d& point, const world::LineSegment& segment) {
  const Eigen::Vector2d along = segment.to - segment.from;
  const double length_squared = along.squaredNorm();
  const double t = length_squared > 0 ? std::clamp((point - segment.from).dot(along) / length_squared, 0.0, 1.0) : 0.0;
  return (segment.from + t * along - point).norm();
}
}  // namespace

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
      double nearest = std::numeric_limits<double>::infinity();
      for (const world::LineSegment& segment : field.line_segments)
        nearest = std::min(nearest, distance_to_segment(point, segment));
      for (const world::LineCircle& circle : field.line_circles)
        nearest = std::min(nearest, std::abs((point - circle.centre).norm() - circle.radius_mm));
      distance_[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(column)] =
          static_cast<float>(nearest);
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
