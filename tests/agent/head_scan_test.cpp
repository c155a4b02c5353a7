#include "core/agent/head_scan.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace autocolor::agent {
namespace {

TEST(HeadScan, SweepsATriangleFromCentreToLeftToRightAndBack) {
  const HeadScan scan{1.2, 4.0, -0.1};
  EXPECT_NEAR(scan.at(0.0).pan, 0.0, 1e-12);
  EXPECT_NEAR(scan.at(1.0).pan, 1.2, 1e-12);   // a quarter period: the left end
  EXPECT_NEAR(scan.at(2.0).pan, 0.0, 1e-12);
  EXPECT_NEAR(scan.at(3.0).pan, -1.2, 1e-12);  // three quarters: the right end
  EXPECT_NEAR(scan.at(4.0).pan, 0.0, 1e-12);
  EXPECT_NEAR(scan.at(0.5).pan, 0.6, 1e-12);
  EXPECT_NEAR(scan.at(6.5).pan, -0.6, 1e-12);  // periodic: 6.5 s is 2.5 s into the second sweep
  EXPECT_DOUBLE_EQ(scan.at(2.7).tilt, -0.1);
}

TEST(HeadScan, PanRateIsFourAmplitudesPerPeriodEverywhere) {
  const HeadScan scan{1.0, 2.0, 0.0};
  const double dt = 1e-3, expected_rate = 4 * scan.amplitude_rad / scan.period_s;
  double max_rate = 0, min_pan = 0, max_pan = 0;
  for (double t = 0; t < 10; t += dt) {
    max_rate = std::max(max_rate, std::abs(scan.at(t + dt).pan - scan.at(t).pan) / dt);
    min_pan = std::min(min_pan, scan.at(t).pan);
    max_pan = std::max(max_pan, scan.at(t).pan);
  }
  EXPECT_NEAR(max_rate, expected_rate, 1e-6);
  EXPECT_NEAR(min_pan, -1.0, 1e-2);
  EXPECT_NEAR(max_pan, 1.0, 1e-2);
}

}  // namespace
}  // namespace autocolor::agent
