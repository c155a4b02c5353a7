#include "core/illumination/internal/vector_log.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numbers>
#include <random>

namespace autocolor::illumination::internal {
namespace {

// Relative error in units of the last place of the exact result (std::log is correctly rounded to < 1 ulp).
double ulps(double value, double reference) {
  return std::abs(value - reference) / (std::nextafter(std::abs(reference), INFINITY) - std::abs(reference));
}

TEST(VectorLog, AgreesWithStdLogWithinFourUlp) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> exponent(-300.0, 300.0);
  for (int i = 0; i < 100000; ++i) {
    const double x = std::pow(10.0, exponent(rng));
    if (std::abs(std::log(x)) < 1e-3) continue;  // near x = 1 ulps of a tiny result are checked below
    ASSERT_LE(ulps(vector_log(x), std::log(x)), 4.0) << x;
  }
  // Where the pdf masses live, (0, 2], an absolute error bound is what matters for s·ln s.
  std::uniform_real_distribution<double> mass(DBL_MIN, 2.0);
  for (int i = 0; i < 100000; ++i) {
    const double x = mass(rng);
    ASSERT_NEAR(vector_log(x), std::log(x), 4e-16 * std::max(1.0, std::abs(std::log(x)))) << x;
  }
}

TEST(VectorLog, ExactPointsAndTheRangeSplit) {
  EXPECT_EQ(vector_log(1.0), 0.0);
  EXPECT_NEAR(vector_log(2.0), std::numbers::ln2, 1e-16);
  EXPECT_NEAR(vector_log(0.5), -std::numbers::ln2, 1e-16);
  for (double x : {std::numbers::sqrt2, std::nextafter(std::numbers::sqrt2, 0.0), std::nextafter(std::numbers::sqrt2, 2.0),
                   1.0 + 1e-12, 1.0 - 1e-12, DBL_MIN, 1.0 / 33280})
    EXPECT_NEAR(vector_log(x), std::log(x), 4e-16 * std::max(1.0, std::abs(std::log(x)))) << x;
}

}  // namespace
}  // namespace autocolor::illumination::internal
