#include "core/color/gaussian_model.hpp"

#include <cassert>
#include <cmath>
#include <numbers>

#include <Eigen/Cholesky>

namespace autocolor::color {

GaussianModel fit_gaussian(std::span<const cv::Vec3b> samples) {
  assert(!samples.empty());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_of_products = Eigen::Matrix3d::Zero();
  for (const cv::Vec3b& s : samples) {
    const Eigen::Vector3d x(s[0], s[1], s[2]);
    sum += x;
    sum_of_products.noalias() += x * x.transpose();
  }
  const double n = static_cast<double>(samples.size());
  GaussianModel model;
  model.mean = sum / n;
  model.covariance = sum_of_products / n - model.mean * model.mean.transpose();
  model.covariance = 0.5 * (model.covariance + model.covariance.transpose());
  model.covariance.diagonal().array() += kQuantisationVariance;
  model.sample_count = n;
  return model;
}

double log_peak_density(const GaussianModel& model) {
  const Eigen::LLT<Eigen::Matrix3d> llt(model.covariance);
  assert(llt.info() == Eigen::Success);
  const double log_det = 2.0 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
  return -0.5 * (3.0 * std::log(2.0 * std::numbers::pi) + log_det);
}

double log_density(const GaussianModel& model, const Eigen::Vector3d& pixel) {
  const Eigen::LLT<Eigen::Matrix3d> llt(model.covariance);
  assert(llt.info() == Eigen::Success);
  const Eigen::Vector3d whitened = llt.matrixL().solve(pixel - model.mean);
  return log_peak_density(model) - 0.5 * whitened.squaredNorm();
}

bool is_valid(const GaussianModel& model) {
  if (!model.mean.allFinite() || !model.covariance.allFinite()) return false;
  if (!model.covariance.isApprox(model.covariance.transpose(), 1e-12)) return false;
  if (!(model.sample_count >= 0)) return false;
  return Eigen::LLT<Eigen::Matrix3d>(model.covariance).info() == Eigen::Success;
}

}  // namespace autocolor::color
