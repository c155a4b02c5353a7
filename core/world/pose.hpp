#pragma once
// Planar robot poses on the field: millimetres and radians, field frame centred on the centre spot.

#include <cmath>
#include <numbers>

#include <Eigen/Core>

namespace autocolor::world {

// Wraps an angle into (-pi, pi].
inline double normalize_angle(double radians) {
  double wrapped = std::remainder(radians, 2.0 * std::numbers::pi);
  if (wrapped <= -std::numbers::pi) wrapped += 2.0 * std::numbers::pi;
  return wrapped;
}

inline constexpr double deg_to_rad(double degrees) { return degrees * std::numbers::pi / 180.0; }
inline constexpr double rad_to_deg(double radians) { return radians * 180.0 / std::numbers::pi; }

struct Pose2D {
  double x = 0;      // mm, towards the yellow goal
  double y = 0;      // mm, to the left when facing the yellow goal
  double theta = 0;  // rad, 0 facing +x, counter-clockwise positive

  Eigen::Vector2d position() const { return {x, y}; }
};

// a ⊕ b: the pose b, given in a's frame, expressed in the frame a is given in.
inline Pose2D compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, normalize_angle(a.theta + b.theta)};
}

// a ⊖ b = b⁻¹ ⊕ a: where a lies as seen from b (so compose(b, between(a, b)) == a).
inline Pose2D between(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(b.theta), s = std::sin(b.theta);
  const double dx = a.x - b.x, dy = a.y - b.y;
  return {c * dx + s * dy, -s * dx + c * dy, normalize_angle(a.theta - b.theta)};
}

// A field point seen from the robot: distance (mm) and bearing (rad, left positive).
struct RangeBearing {
  double range = 0;
  double bearing = 0;
};

inline RangeBearing range_bearing(const Pose2D& from, const Eigen::Vector2d& point) {
  const double dx = point.x() - from.x, dy = point.y() - from.y;
  return {std::hypot(dx, dy), normalize_angle(std::atan2(dy, dx) - from.theta)};
}

}  // namespace autocolor::world
