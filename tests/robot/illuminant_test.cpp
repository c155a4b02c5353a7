#include "robot/sim/illuminant.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace autocolor::sim {
namespace {

// Kim et al. (2002) cubic-spline fit of the Planckian locus: an independent approximation to check against.
Eigen::Vector2d kim_xy(double t) {
  const double x = t <= 4000 ? -0.2661239e9 / (t * t * t) - 0.2343589e6 / (t * t) + 0.8776956e3 / t + 0.179910
                             : -3.0258469e9 / (t * t * t) + 2.1070379e6 / (t * t) + 0.2226347e3 / t + 0.240390;
  const double y = t <= 2222   ? -1.1063814 * x * x * x - 1.34811020 * x * x + 2.18555832 * x - 0.20219683
                   : t <= 4000 ? -0.9549476 * x * x * x - 1.37418593 * x * x + 2.09137015 * x - 0.16748867
                               : 3.0817580 * x * x * x - 5.87338670 * x * x + 3.75112997 * x - 0.37001483;
  return {x, y};
}

TEST(Illuminant, PlanckianLocusMatchesAnIndependentFitFrom2300To6500K) {
  for (double t = 2300; t <= 6500; t += 100) {
    SCOPED_TRACE(t);
    const Eigen::Vector2d xy = planckian_xy(t), reference = kim_xy(t);
    EXPECT_NEAR(xy.x(), reference.x(), 1.5e-3);
    EXPECT_NEAR(xy.y(), reference.y(), 1.5e-3);
  }
}

TEST(Illuminant, UnitLuminanceAndWarmerAtLowerTemperature) {
  double previous_blue_over_red = -1;
  for (double t : {1500.0, 2300.0, 3500.0, 4000.0, 6500.0, 10000.0}) {
    const Eigen::Vector3d rgb = illuminant_rgb(t);
    // Luminance of linear sRGB is Y.
    if (t >= 2300) {
      EXPECT_NEAR(0.2126 * rgb.x() + 0.7152 * rgb.y() + 0.0722 * rgb.z(), 1.0, 1e-3) << t;
    }
    EXPECT_GT(rgb.z() / rgb.x(), previous_blue_over_red) << t;
    previous_blue_over_red = rgb.z() / rgb.x();
  }
  // Near 6500 K a black body is close to D65, sRGB's white: nearly equal channels.
  const Eigen::Vector3d near_white = illuminant_rgb(6500);
  EXPECT_NEAR(near_white.x() / near_white.y(), 1.0, 0.08);
  EXPECT_NEAR(near_white.z() / near_white.y(), 1.0, 0.15);
}

}  // namespace
}  // namespace autocolor::sim
