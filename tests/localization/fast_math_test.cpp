#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/localization/internal/fast_atan2.hpp"
#include "core/localization/internal/random.hpp"
#include "core/localization/internal/small_angle.hpp"

namespace autocolor::localization::internal {
namespace {

TEST(FastAtan2, AgreesWithStdAtan2WithinTenMicroradiansEverywhere) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(-1, 1);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double y = unit(rng), x = unit(rng);
    worst = std::max(worst, std::abs(fast_atan2(y, x) - std::atan2(y, x)));
  }
  for (double y : {-1.0, 0.0, 1.0})
    for (double x : {-1.0, 0.0, 1.0}) worst = std::max(worst, std::abs(fast_atan2(y, x) - std::atan2(y, x)));
  EXPECT_LT(worst, 1e-5);
}

TEST(SmallAngleSinCos, AgreesWithStdWithinATenthOfAPicoradianOverAWholeTurn) {
  double worst = 0;
  for (double angle = -3.2; angle <= 3.2; angle += 1e-4) {
    const SinCos fast = small_angle_sincos(angle);
    worst = std::max({worst, std::abs(fast.sin - std::sin(angle)), std::abs(fast.cos - std::cos(angle))});
  }
  EXPECT_LT(worst, 1e-13);
}

TEST(NormalSampler, HasUnitMomentsAndGaussianTails) {
  std::mt19937_64 rng(2);
  NormalSampler normal;
  constexpr int n = 400000;
  double sum = 0, squares = 0;
  int beyond_two = 0;
  for (int i = 0; i < n; ++i) {
    const double z = normal(rng);
    sum += z;
    squares += z * z;
    beyond_two += std::abs(z) > 2;
  }
  // Standard errors: mean 1/√n ≈ 0.0016, variance √(2/n) ≈ 0.0022, tail share √(p(1−p)/n) ≈ 0.00033.
  EXPECT_NEAR(sum / n, 0, 0.008);
  EXPECT_NEAR(squares / n, 1, 0.011);
  EXPECT_NEAR(static_cast<double>(beyond_two) / n, 0.0455, 0.0017);
}

}  // namespace
}  // namespace autocolor::localization::internal
