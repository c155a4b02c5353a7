#include "core/learning/internal/ray_cast.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace autocolor::learning::internal {

std::optional<double> hit_cylinder(const Eigen::Vector3d& origin, const Eigen::Vector3d& ray,
                                   const Eigen::Vector2d& centre, double radius, double top) {
  std::optional<double> nearest;
  const Eigen::Vector2d o = origin.head<2>() - centre, d = ray.head<2>();
  const double a = d.squaredNorm(), b = 2 * o.dot(d), c = o.squaredNorm() - radius * radius;
  const double discriminant = b * b - 4 * a * c;
  if (a > 1e-12 && discriminant >= 0) {
    const double t = (-b - std::sqrt(discriminant)) / (2 * a);
    const double z = origin.z() + t * ray.z();
    if (t > 0 && z >= 0 && z <= top) nearest = t;
  }
  // The top cap, seen from above.
  if (origin.z() > top && ray.z() < -1e-12) {
    const double t = (top - origin.z()) / ray.z();
    const Eigen::Vector2d at = o + t * d;
    if (at.squaredNorm() <= radius * radius && (!nearest || t < *nearest)) nearest = t;
  }
  return nearest;
}

std::optional<double> hit_sphere(const Eigen::Vector3d& origin, const Eigen::Vector3d& ray,
                                 const Eigen::Vector3d& centre, double radius) {
  const Eigen::Vector3d o = origin - centre;
  const double b = o.dot(ray), c = o.squaredNorm() - radius * radius, discriminant = b * b - c;
  if (discriminant < 0) return std::nullopt;
  const double t = -b - std::sqrt(discriminant);
  if (t <= 0) return std::nullopt;
  return t;
}

std::optional<double> hit_box(const Eigen::Vector3d& origin, const Eigen::Vector3d& ray,
                              const world::FieldObject& box) {
  // In the box's frame: x along its facing, y across it.
  const double c = std::cos(box.facing_rad), s = std::sin(box.facing_rad);
  const double ox = origin.x() - box.position.x(), oy = origin.y() - box.position.y();
  const Eigen::Vector3d o(c * ox + s * oy, -s * ox + c * oy, origin.z());
  const Eigen::Vector3d d(c * ray.x() + s * ray.y(), -s * ray.x() + c * ray.y(), ray.z());
  const Eigen::Vector3d low(-0.5 * box.depth_mm, -0.5 * box.width_mm, 0);
  const Eigen::Vector3d high(0.5 * box.depth_mm, 0.5 * box.width_mm, box.height_mm);
  double enter = 0, leave = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(d[axis]) < 1e-12) {
      if (o[axis] < low[axis] || o[axis] > high[axis]) return std::nullopt;
      continue;
    }
    double t0 = (low[axis] - o[axis]) / d[axis], t1 = (high[axis] - o[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
  }
  if (enter > leave || enter <= 0) return std::nullopt;
  return enter;
}

std::optional<double> hit_object(const Eigen::Vector3d& origin, const Eigen::Vector3d& ray,
                                 const world::FieldObject& object) {
  switch (object.kind) {
    case world::ObjectKind::Beacon:
      return hit_cylinder(origin, ray, object.position, object.radius_mm, object.top_mm());
    case world::ObjectKind::Ball:
      return hit_sphere(origin, ray, {object.position.x(), object.position.y(), object.radius_mm}, object.radius_mm);
    case world::ObjectKind::Goal:
    case world::ObjectKind::Robot:
      return hit_box(origin, ray, object);
  }
  return std::nullopt;
}

std::array<Eigen::Vector3d, 8> bounding_corners(const world::FieldObject& object) {
  double along = object.radius_mm, across = object.radius_mm, height = object.top_mm(), facing = 0;
  if (object.kind == world::ObjectKind::Ball) height = 2 * object.radius_mm;
  if (object.kind == world::ObjectKind::Goal || object.kind == world::ObjectKind::Robot) {
    along = 0.5 * object.depth_mm, across = 0.5 * object.width_mm, height = object.height_mm;
    facing = object.facing_rad;
  }
  const Eigen::Vector2d forward(std::cos(facing), std::sin(facing)), left(-forward.y(), forward.x());
  std::array<Eigen::Vector3d, 8> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector2d at =
        object.position + ((i & 1) ? along : -along) * forward + ((i & 2) ? across : -across) * left;
    corners[static_cast<std::size_t>(i)] = {at.x(), at.y(), (i & 4) ? height : 0.0};
  }
  return corners;
}

}  // namespace autocolor::learning::internal
