#pragma once
// Seeded pixel samples from known distributions, for color model and color map tests.

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

namespace autocolor::testing {

// A pixel value rounded to integer levels and clipped to 0..255, as a camera delivers it.
inline cv::Vec3b to_pixel(const Eigen::Vector3d& x) {
  cv::Vec3b p;
  for (int c = 0; c < 3; ++c) p[c] = static_cast<unsigned char>(std::clamp(std::lround(x[c]), 0L, 255L));
  return p;
}

inline std::vector<cv::Vec3b> gaussian_pixels(const Eigen::Vector3d& mean, const Eigen::Matrix3d& covariance,
                                              std::size_t count, std::mt19937_64& rng) {
  const Eigen::Matrix3d l = covariance.llt().matrixL();
  std::normal_distribution<double> normal;
  std::vector<cv::Vec3b> pixels;
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d z(normal(rng), normal(rng), normal(rng));
    pixels.push_back(to_pixel(mean + l * z));
  }
  return pixels;
}

inline Eigen::Matrix3d isotropic(double sigma) { return Eigen::Matrix3d::Identity() * sigma * sigma; }

}  // namespace autocolor::testing
