#pragma once
// Whether a set of pixels can come from one surface: a robust (median, MAD) spread per channel, and the
// samples left once the outliers far from the median are dropped.

#include <span>
#include <vector>

#include <opencv2/core/matx.hpp>

namespace autocolor::learning::internal {

struct RobustSpread {
  cv::Vec3d median{0, 0, 0};
  cv::Vec3d sd{0, 0, 0};  // 1.4826 · MAD per channel (Y, Cb, Cr), floored at one level
  std::vector<cv::Vec3b> inliers;
  double outlier_share = 0;
};

// An outlier lies more than `outlier_sds` robust sds from the median in Cb or Cr, or more than twice that in Y
// (shading spreads brightness across one surface far more than chroma).
RobustSpread robust_spread(std::span<const cv::Vec3b> samples, double outlier_sds);

}  // namespace autocolor::learning::internal
