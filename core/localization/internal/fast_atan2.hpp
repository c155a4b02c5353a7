#pragma once
// atan2 to within 1e-5 rad (a minimax polynomial on [0, 1] and octant folding): the likelihood compares bearing
// errors against a noise of several degrees, so this is exact enough and several times cheaper than std::atan2.

#include <cmath>
#include <numbers>

namespace autocolor::localization::internal {

inline double fast_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double big = ax > ay ? ax : ay, small = ax > ay ? ay : ax;
  if (big == 0.0) return 0.0;
  const double t = small / big, t2 = t * t;
  double r = ((((((-0.0040540580 * t2 + 0.0218612288) * t2 - 0.0559098861) * t2 + 0.0964200441) * t2 -
                0.1390853351) * t2 + 0.1994653599) * t2 - 0.3332985605) * t2 * t + t;
  if (ay > ax) r = 0.5 * std::numbers::pi - r;
  if (x < 0) r = std::numbers::pi - r;
  return y < 0 ? -r : r;
}

}  // namespace autocolor::localization::internal
