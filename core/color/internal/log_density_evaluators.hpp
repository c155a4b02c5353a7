#pragma once
// Models prepared for evaluating many pixels: the factorisation or the bin logs computed once.

#include <cassert>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include "core/color/gaussian_model.hpp"
#include "core/color/histogram_model.hpp"

namespace autocolor::color::internal {

struct GaussianLogDensity {
  explicit GaussianLogDensity(const GaussianModel& model)
      : mean(model.mean), precision(model.covariance.inverse()), log_peak(log_peak_density(model)) {
    assert(Eigen::LLT<Eigen::Matrix3d>(model.covariance).info() == Eigen::Success);
  }
  double operator()(const Eigen::Vector3d& pixel) const {
    const Eigen::Vector3d d = pixel - mean;
    return log_peak - 0.5 * d.dot(precision * d);
  }
  Eigen::Vector3d mean;
  Eigen::Matrix3d precision;
  double log_peak;
};

struct HistogramLogDensity {
  explicit HistogramLogDensity(const HistogramModel& model)
      : bins(model.bins_per_channel), log_bins(bin_log_densities(model)) {}
  double operator()(const Eigen::Vector3d& pixel) const {
    const std::size_t index =
        (static_cast<std::size_t>(channel_bin(pixel[0], bins)) * bins + channel_bin(pixel[1], bins)) * bins +
        channel_bin(pixel[2], bins);
    return log_bins[index];
  }
  int bins;
  std::vector<double> log_bins;
};

}  // namespace autocolor::color::internal
