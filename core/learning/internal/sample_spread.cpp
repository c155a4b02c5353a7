#include "core/learning/internal/sample_spread.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace autocolor::learning::internal {

namespace {
double median_of(std::vector<double>& values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// 1.4826 · MAD estimates a normal sd; never below one level, so a flat synthetic patch keeps its neighbours.
constexpr double kMadToSd = 1.4826;
constexpr double kMinSd = 1.0;

// The median of `values` and 1.4826 · their MAD (floored); reorders `values`.
std::pair<double, double> median_and_sd(std::vector<double>& values) {
  const double median = median_of(values);
  for (double& value : values) value = std::abs(value - median);
  return {median, std::max(kMinSd, kMadToSd * median_of(values))};
}
}  // namespace

RobustSpread robust_spread(std::span<const cv::Vec3b> samples, double outlier_sds, double shading_share,
                           double face_chroma_share) {
  assert(!samples.empty());
  RobustSpread spread;
  const std::size_t n = samples.size();
  std::vector<double> values(n);
  for (int channel = 0; channel < 3; ++channel) {
    for (std::size_t i = 0; i < n; ++i) values[i] = samples[i][channel];
    std::tie(spread.median[channel], spread.sd[channel]) = median_and_sd(values);
  }

  const Eigen::Vector3d median(spread.median[0], spread.median[1], spread.median[2]);
  const Eigen::Vector3d from_black = median - Eigen::Vector3d(0, 128, 128);
  const Eigen::Vector3d line = from_black.norm() >= 1 ? Eigen::Vector3d(from_black.normalized()) : Eigen::Vector3d::UnitX();
  std::vector<double> along(n);
  std::array<std::vector<double>, 3> across;
  for (auto& channel : across) channel.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d offset = Eigen::Vector3d(samples[i][0], samples[i][1], samples[i][2]) - median;
    along[i] = offset.dot(line);
    const Eigen::Vector3d rest = offset - along[i] * line;
    for (std::size_t c = 0; c < 3; ++c) across[c][i] = rest[static_cast<Eigen::Index>(c)];
  }
  // Robust centres and sds of both parts (copies: median_and_sd reorders).
  std::vector<double> scratch = along;
  const auto [along_centre, along_sd] = median_and_sd(scratch);
  std::array<std::pair<double, double>, 3> across_spread;
  for (std::size_t c = 0; c < 3; ++c) {
    scratch = across[c];
    across_spread[c] = median_and_sd(scratch);
  }

  const double along_reach = std::max(2 * outlier_sds * along_sd, shading_share * from_black.norm());
  const double across_reach = face_chroma_share * from_black.tail<2>().norm();
  spread.inliers.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    bool inlier = std::abs(along[i] - along_centre) <= along_reach;
    for (std::size_t c = 0; c < 3; ++c)
      inlier = inlier && std::abs(across[c][i] - across_spread[c].first) <=
                             std::max(outlier_sds * across_spread[c].second, across_reach);
    if (inlier) spread.inliers.push_back(samples[i]);
  }
  spread.outlier_share = 1.0 - static_cast<double>(spread.inliers.size()) / static_cast<double>(n);
  return spread;
}

}  // namespace autocolor::learning::internal
