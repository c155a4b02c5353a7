#include "core/learning/localizing_tracker.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace autocolor::learning {

std::optional<agent::CameraFrame> LocalizingTracker::next_frame(const color::ColorMap* known) {
  const agent::LocalizedFrame* step = robot_.step(known, rng_);
  if (!step) return std::nullopt;
  return step->frame;
}

PoseUncertainty LocalizingTracker::uncertainty() const {
  const Eigen::Matrix3d& covariance = robot_.estimate().covariance;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> position(covariance.topLeftCorner<2, 2>(), Eigen::EigenvaluesOnly);
  return {std::sqrt(std::max(0.0, position.eigenvalues().maxCoeff())), std::sqrt(std::max(0.0, covariance(2, 2)))};
}

}  // namespace autocolor::learning
