#pragma once
// sin and cos of the small angle a particle turns in one step, by Taylor polynomials (error < 1e-13 below
// 0.25 rad); larger angles go to std::sin and std::cos.

#include <cmath>

namespace autocolor::localization::internal {

struct SinCos {
  double sin = 0, cos = 1;
};

inline SinCos small_angle_sincos(double angle) {
  constexpr double kPolynomialLimit = 0.25;
  if (std::abs(angle) > kPolynomialLimit) return {std::sin(angle), std::cos(angle)};
  const double a2 = angle * angle;
  // Horner form of the series to the x^9 and x^10 terms.
  const double sin = angle * (1 - a2 / 6 * (1 - a2 / 20 * (1 - a2 / 42 * (1 - a2 / 72))));
  const double cos = 1 - a2 / 2 * (1 - a2 / 12 * (1 - a2 / 30 * (1 - a2 / 56 * (1 - a2 / 90))));
  return {sin, cos};
}

}  // namespace autocolor::localization::internal
