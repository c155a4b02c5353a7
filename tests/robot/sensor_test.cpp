#include "robot/sim/sensor.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace autocolor::sim {
namespace {

// A frame of one material with full, even light.
SurfaceImage flat(std::uint8_t material) {
  const world::CameraIntrinsics intrinsics;
  SurfaceImage surfaces;
  surfaces.material = cv::Mat1b(intrinsics.height, intrinsics.width, material);
  surfaces.shade = cv::Mat1f(intrinsics.height, intrinsics.width, 1.0f);
  surfaces.object_id = cv::Mat1b(intrinsics.height, intrinsics.width, kCarpetId);
  return surfaces;
}

cv::Scalar centre_mean(const color::YccImage& frame, cv::Scalar* sd = nullptr) {
  cv::Scalar mean, deviation;
  cv::meanStdDev(frame(cv::Rect(84, 60, 40, 40)), mean, deviation);
  if (sd) *sd = deviation;
  return mean;
}

const std::vector<Material> kMaterials = {{Eigen::Vector3f::Constant(0.6f), color::label_of(color::FieldColor::White)}};

TEST(Sensor, WhiteBalanceIsNeutralOnlyUnderTheCalibrationLight) {
  CameraSensor sensor({});
  std::mt19937_64 rng(1);
  color::YccImage frame;
  sensor.expose(flat(0), kMaterials, {1000, 3500}, rng, frame);
  const cv::Scalar calibrated = centre_mean(frame);
  EXPECT_NEAR(calibrated[1], 128, 1.0);
  EXPECT_NEAR(calibrated[2], 128, 1.0);
  sensor.expose(flat(0), kMaterials, {1000, 2300}, rng, frame);
  EXPECT_GT(centre_mean(frame)[2], 128 + 15);  // tungsten makes grey look orange
  EXPECT_LT(centre_mean(frame)[1], 128 - 15);
  sensor.expose(flat(0), kMaterials, {1000, 6500}, rng, frame);
  EXPECT_GT(centre_mean(frame)[1], 128 + 5);  // daylight makes it bluish
}

TEST(Sensor, RelativeNoiseGrowsAsTheLightFallsAndBrightLightClips) {
  CameraSensor sensor({});
  std::mt19937_64 rng(2);
  color::YccImage frame;
  cv::Scalar sd_dim, sd_bright;
  sensor.expose(flat(0), kMaterials, {200, 3500}, rng, frame);
  const double dim = centre_mean(frame, &sd_dim)[0];
  sensor.expose(flat(0), kMaterials, {1000, 3500}, rng, frame);
  const double bright = centre_mean(frame, &sd_bright)[0];
  EXPECT_GT(bright, dim + 40);
  EXPECT_GT(sd_dim[0] / dim, 1.3 * sd_bright[0] / bright);
  sensor.expose(flat(0), kMaterials, {20000, 3500}, rng, frame);
  EXPECT_EQ(centre_mean(frame)[0], 255);
}

TEST(Sensor, CornersAreDarkerAndBluish) {
  CameraSensor sensor({});
  std::mt19937_64 rng(3);
  color::YccImage frame;
  sensor.expose(flat(0), kMaterials, {1000, 3500}, rng, frame);
  const cv::Scalar corner = cv::mean(frame(cv::Rect(0, 0, 12, 12)));
  const cv::Scalar centre = centre_mean(frame);
  EXPECT_LT(corner[0], 0.85 * centre[0]);
  EXPECT_GT(corner[1], centre[1] + 5);
}

TEST(Sensor, SameSeedSameFrame) {
  CameraSensor sensor({});
  color::YccImage a, b;
  std::mt19937_64 rng_a(9), rng_b(9);
  sensor.expose(flat(0), kMaterials, {700, 3000}, rng_a, a);
  sensor.expose(flat(0), kMaterials, {700, 3000}, rng_b, b);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0);
}

}  // namespace
}  // namespace autocolor::sim
