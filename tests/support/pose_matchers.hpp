#pragma once
// Pose matchers shared by the tests: PoseNear(expected, mm, rad).

#include <cmath>
#include <ostream>

#include <gmock/gmock.h>

#include "core/world/pose.hpp"

namespace autocolor::world {
inline void PrintTo(const Pose2D& pose, std::ostream* out) {
  *out << "(" << pose.x << " mm, " << pose.y << " mm, " << rad_to_deg(pose.theta) << " deg)";
}
}  // namespace autocolor::world

namespace autocolor::test {

MATCHER_P3(PoseNear, expected, position_tolerance_mm, angle_tolerance_rad, "") {
  const double position_error = std::hypot(arg.x - expected.x, arg.y - expected.y);
  const double angle_error = std::abs(world::normalize_angle(arg.theta - expected.theta));
  *result_listener << "position off by " << position_error << " mm, heading off by " << angle_error << " rad";
  return position_error <= position_tolerance_mm && angle_error <= angle_tolerance_rad;
}

}  // namespace autocolor::test
