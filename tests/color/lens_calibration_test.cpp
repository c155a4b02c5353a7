#include "core/color/lens_calibration.hpp"

#include <gtest/gtest.h>

namespace autocolor::color {
namespace {

LensCalibration calibration(double r, double g, double b, bool red_measured, bool blue_measured) {
  LensCalibration made;
  made.vignetting.corner_gain = Eigen::Array3d(r, g, b);
  made.measured = {red_measured, true, blue_measured};
  return made;
}

// A first start that saw no line took green's gain for red (0.43, the lens's is 0.30); a later one measured red on
// the lines and green a little differently. Red takes the measurement; green, measured both times, keeps the gain
// the stored maps were learned through.
TEST(LensCalibration, AChannelTakesItsFirstMeasurementAndKeepsIt) {
  const LensCalibration first = calibration(0.43, 0.43, 0.72, false, true);
  const LensCalibration later = calibration(0.30, 0.42, 0.71, true, true);
  const std::optional<LensCalibration> updated = update_lens_calibration(first, later);
  ASSERT_TRUE(updated.has_value());
  EXPECT_DOUBLE_EQ(updated->vignetting.corner_gain[0], 0.30);
  EXPECT_DOUBLE_EQ(updated->vignetting.corner_gain[1], 0.43);
  EXPECT_DOUBLE_EQ(updated->vignetting.corner_gain[2], 0.72);
  EXPECT_TRUE(updated->complete());

  // Once complete, a start that saw no line (red green's again) changes nothing.
  EXPECT_EQ(update_lens_calibration(updated, calibration(0.44, 0.44, 0.73, false, true)), updated);
  EXPECT_EQ(describe(*updated), "corner gain r 0.300 (measured), g 0.430 (measured), b 0.720 (measured)");
}

TEST(LensCalibration, WithNothingStoredOrNothingMeasuredTheOtherIsTaken) {
  const LensCalibration only = calibration(0.43, 0.43, 0.72, false, true);
  EXPECT_EQ(update_lens_calibration(std::nullopt, only), only);
  EXPECT_EQ(update_lens_calibration(only, std::nullopt), only);
  EXPECT_FALSE(update_lens_calibration(std::nullopt, std::nullopt).has_value());
  // A channel green's gain stood in for both times stays as stored.
  EXPECT_DOUBLE_EQ(update_lens_calibration(only, calibration(0.41, 0.41, 0.70, false, true))->vignetting.corner_gain[0], 0.43);
}

TEST(LensCalibration, AnEstimatesMeasuredChannelsAreItsSurfaces) {
  VignettingEstimate estimate;
  estimate.ok = true;
  estimate.vignetting.corner_gain = Eigen::Array3d(0.43, 0.43, 0.72);
  estimate.measured_on = {-1, 0, 1};
  const LensCalibration made = lens_calibration_of(estimate);
  EXPECT_EQ(made.measured, (std::array<bool, 3>{false, true, true}));
  EXPECT_DOUBLE_EQ(made.vignetting.corner_gain[2], 0.72);
}

}  // namespace
}  // namespace autocolor::color
