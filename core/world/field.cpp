#include "core/world/field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/world/segment.hpp"

namespace autocolor::world {

bool FieldObject::has_color(FieldColor color) const {
  return std::any_of(bands.begin(), bands.end(), [color](const ColorBand& band) { return band.color == color; });
}

const FieldObject* FieldStructure::find(const std::string& id) const {
  for (const FieldObject& object : objects)
    if (object.id == id) return &object;
  return nullptr;
}

std::vector<const FieldObject*> FieldStructure::objects_with_color(FieldColor color) const {
  std::vector<const FieldObject*> found;
  for (const FieldObject& object : objects)
    if (object.has_color(color)) found.push_back(&object);
  return found;
}

namespace {
double distance_to_segment(const Eigen::Vector2d& point, const LineSegment& segment) {
  return world::distance_to_segment(point, segment.from, segment.to);
}
}  // namespace

bool FieldStructure::on_line(const Eigen::Vector2d& point) const {
  const double half_width = 0.5 * line_width_mm;
  for (const LineSegment& segment : line_segments)
    if (distance_to_segment(point, segment) <= half_width) return true;
  for (const LineCircle& circle : line_circles)
    if (std::abs((point - circle.centre).norm() - circle.radius_mm) <= half_width) return true;
  return false;
}

double FieldStructure::distance_to_nearest_line(const Eigen::Vector2d& point) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const LineSegment& segment : line_segments) nearest = std::min(nearest, distance_to_segment(point, segment));
  for (const LineCircle& circle : line_circles)
    nearest = std::min(nearest, std::abs((point - circle.centre).norm() - circle.radius_mm));
  return nearest;
}

bool FieldStructure::on_carpet(const Eigen::Vector2d& point) const {
  return std::abs(point.x()) <= 0.5 * carpet_length_mm && std::abs(point.y()) <= 0.5 * carpet_width_mm;
}

void add_standard_lines(FieldStructure& field, double penalty_depth_mm, double penalty_width_mm,
                        double centre_circle_radius_mm) {
  const double hx = 0.5 * field.play_length_mm, hy = 0.5 * field.play_width_mm;
  auto segment = [&field](double x0, double y0, double x1, double y1) {
    field.line_segments.push_back({{x0, y0}, {x1, y1}});
  };
  segment(-hx, -hy, hx, -hy);
  segment(-hx, hy, hx, hy);
  segment(-hx, -hy, -hx, hy);
  segment(hx, -hy, hx, hy);
  segment(0, -hy, 0, hy);
  const double py = 0.5 * penalty_width_mm;
  for (double side : {-1.0, 1.0}) {
    const double goal_line = side * hx, box_edge = side * (hx - penalty_depth_mm);
    segment(box_edge, -py, box_edge, py);
    segment(goal_line, -py, box_edge, -py);
    segment(goal_line, py, box_edge, py);
  }
  field.line_circles.push_back({{0, 0}, centre_circle_radius_mm});
}

}  // namespace autocolor::world
