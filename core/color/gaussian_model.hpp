#pragma once
// A color's pixels modelled as one 3D Gaussian in YCbCr (paper eq. 2, first form).

#include <span>

#include <Eigen/Core>

#include "core/color/ycbcr.hpp"

namespace autocolor::color {

struct GaussianModel {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  double sample_count = 0;  // how many pixels the model summarises (weights merges)
};

// Variance of the rounding of a continuous channel value to an integer level (uniform on a unit interval).
inline constexpr double kQuantisationVariance = 1.0 / 12.0;

// Maximum-likelihood fit; the covariance gets a small floor so a flat patch stays invertible.
// The floor is kQuantisationVariance on the diagonal: each integer sample stands for a value spread
// uniformly over [v - 1/2, v + 1/2), and that spread adds exactly 1/12 per channel. Needs >= 1 sample.
GaussianModel fit_gaussian(std::span<const cv::Vec3b> samples);

// log p(pixel | color) under the Gaussian.
double log_density(const GaussianModel& model, const Eigen::Vector3d& pixel);

// The log-density at the mean: -1/2 log((2 pi)^3 |covariance|).
double log_peak_density(const GaussianModel& model);

// Whether the covariance is symmetric positive definite with finite entries (checked on external input).
bool is_valid(const GaussianModel& model);

}  // namespace autocolor::color
