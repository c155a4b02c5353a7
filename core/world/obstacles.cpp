#include "core/world/obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/world/segment.hpp"

namespace autocolor::world {
namespace {

// A point in the box's own frame: x along its facing, y across.
Eigen::Vector2d in_box_frame(const Footprint& box, const Eigen::Vector2d& point) {
  const double c = std::cos(box.facing_rad), s = std::sin(box.facing_rad);
  const Eigen::Vector2d d = point - box.centre;
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

double distance_to_box(const Eigen::Vector2d& half, const Eigen::Vector2d& local) {
  return std::hypot(std::max(std::abs(local.x()) - half.x(), 0.0), std::max(std::abs(local.y()) - half.y(), 0.0));
}

// Whether the segment a-b (box frame) enters the box: Liang-Barsky clipping against its four sides.
bool segment_enters_box(const Eigen::Vector2d& half, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  double t_in = 0, t_out = 1;
  const Eigen::Vector2d d = b - a;
  for (int axis = 0; axis < 2; ++axis)
    for (double side : {-1.0, 1.0}) {
      // Inside this side: side · (a + t·d)[axis] <= half[axis].
      const double slope = side * d[axis], room = half[axis] - side * a[axis];
      if (slope == 0) {
        if (room < 0) return false;
      } else if (slope > 0) {
        t_out = std::min(t_out, room / slope);
      } else {
        t_in = std::max(t_in, room / slope);
      }
    }
  return t_in <= t_out;
}

}  // namespace

double Footprint::distance_to(const Eigen::Vector2d& point) const {
  if (radius_mm > 0) return std::max(0.0, (point - centre).norm() - radius_mm);
  return distance_to_box(half_size, in_box_frame(*this, point));
}

double Footprint::distance_to(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  if (radius_mm > 0) return std::max(0.0, distance_to_segment(centre, a, b) - radius_mm);
  const Eigen::Vector2d la = in_box_frame(*this, a), lb = in_box_frame(*this, b);
  if (segment_enters_box(half_size, la, lb)) return 0;
  // Apart, a segment and a convex polygon are nearest at an end of the one or a corner of the other.
  double nearest = std::min(distance_to_box(half_size, la), distance_to_box(half_size, lb));
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      nearest = std::min(nearest, distance_to_segment({sx * half_size.x(), sy * half_size.y()}, la, lb));
  return nearest;
}

std::vector<Eigen::Vector2d> Footprint::corners_around(double clearance_mm) const {
  std::vector<Eigen::Vector2d> corners;
  if (radius_mm > 0) {
    constexpr int kSides = 8;
    const double reach = (radius_mm + clearance_mm) / std::cos(std::numbers::pi / kSides);
    for (int k = 0; k < kSides; ++k) {
      const double angle = (2 * k + 1) * std::numbers::pi / kSides;
      corners.push_back(centre + reach * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    }
    return corners;
  }
  const double c = std::cos(facing_rad), s = std::sin(facing_rad);
  const Eigen::Vector2d grown = half_size + Eigen::Vector2d::Constant(clearance_mm);
  for (const auto& [sx, sy] : {std::pair{1.0, 1.0}, {-1.0, 1.0}, {-1.0, -1.0}, {1.0, -1.0}}) {
    const Eigen::Vector2d local(sx * grown.x(), sy * grown.y());
    corners.push_back(centre + Eigen::Vector2d(c * local.x() - s * local.y(), s * local.x() + c * local.y()));
  }
  return corners;
}

std::vector<Footprint> obstacle_footprints(const FieldStructure& field) {
  std::vector<Footprint> footprints;
  for (const FieldObject& object : field.objects) {
    switch (object.kind) {
      case ObjectKind::Beacon:
        footprints.push_back({object.position, object.radius_mm, Eigen::Vector2d::Zero(), 0});
        break;
      case ObjectKind::Goal:
      case ObjectKind::Robot:
        footprints.push_back({object.position, 0, {0.5 * object.depth_mm, 0.5 * object.width_mm}, object.facing_rad});
        break;
      case ObjectKind::Ball:
        break;
    }
  }
  return footprints;
}

double distance_to_nearest(const std::vector<Footprint>& footprints, const Eigen::Vector2d& point) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Footprint& footprint : footprints) nearest = std::min(nearest, footprint.distance_to(point));
  return nearest;
}

}  // namespace autocolor::world
