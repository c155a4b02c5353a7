#include "core/learning/internal/sample_spread.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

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
}  // namespace

RobustSpread robust_spread(std::span<const cv::Vec3b> samples, double outlier_sds) {
  assert(!samples.empty());
  RobustSpread spread;
  std::vector<double> values(samples.size());
  for (int channel = 0; channel < 3; ++channel) {
    for (std::size_t i = 0; i < samples.size(); ++i) values[i] = samples[i][channel];
    const double median = median_of(values);
    for (double& value : values) value = std::abs(value - median);
    spread.median[channel] = median;
    spread.sd[channel] = std::max(kMinSd, kMadToSd * median_of(values));
  }
  spread.inliers.reserve(samples.size());
  for (const cv::Vec3b& sample : samples) {
    bool inlier = std::abs(sample[0] - spread.median[0]) <= 2 * outlier_sds * spread.sd[0];
    for (int channel = 1; channel < 3; ++channel)
      inlier = inlier && std::abs(sample[channel] - spread.median[channel]) <= outlier_sds * spread.sd[channel];
    if (inlier) spread.inliers.push_back(sample);
  }
  spread.outlier_share = 1.0 - static_cast<double>(spread.inliers.size()) / static_cast<double>(samples.size());
  return spread;
}

}  // namespace autocolor::learning::internal
