#pragma once
// Distances between points and straight segments in the field plane.

#include <algorithm>

#include <Eigen/Core>

namespace autocolor::world {

// Distance (mm) from `point` to the segment from `a` to `b`.
inline double distance_to_segment(const Eigen::Vector2d& point, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d along = b - a;
  const double length_squared = along.squaredNorm();
  const double t = length_squared > 0 ? std::clamp((point - a).dot(along) / length_squared, 0.0, 1.0) : 0.0;
  return (a + t * along - point).norm();
}

}  // namespace autocolor::world
