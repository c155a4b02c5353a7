#include "robot/sim/camera_stats.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>

namespace autocolor::sim {
namespace {

double quantile(std::vector<double>& values, double q) {
  const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

cv::Vec3d mean_of(const color::YccImage& frame, const cv::Rect& rect) {
  const cv::Scalar mean = cv::mean(frame(rect));
  return {mean[0], mean[1], mean[2]};
}

}  // namespace

CameraStats measure_camera_stats(const std::vector<color::YccImage>& frames, const CameraStatsOptions& options) {
  if (frames.empty()) throw std::invalid_argument("camera stats: no frames");
  std::array<std::vector<double>, 3> window_sd;
  cv::Vec3d corners_sum(0, 0, 0), centre_sum(0, 0, 0);
  const int w = options.noise_window, cw = options.corner_window, mw = options.centre_window;
  for (const color::YccImage& frame : frames) {
    if (frame.cols < std::max(2 * cw, mw) || frame.rows < std::max(2 * cw, mw) || frame.cols < w || frame.rows < w)
      throw std::invalid_argument("camera stats: a frame is smaller than the measuring windows");
    for (int top = 0; top + w <= frame.rows; top += w) {
      for (int left = 0; left + w <= frame.cols; left += w) {
        cv::Scalar mean, sd;
        cv::meanStdDev(frame(cv::Rect(left, top, w, w)), mean, sd);
        const double to_sample_sd = std::sqrt(double(w * w) / double(w * w - 1));
        for (int c = 0; c < 3; ++c) window_sd[c].push_back(sd[c] * to_sample_sd);
      }
    }
    const int right = frame.cols - cw, bottom = frame.rows - cw;
    corners_sum += 0.25 * (mean_of(frame, {0, 0, cw, cw}) + mean_of(frame, {right, 0, cw, cw}) +
                           mean_of(frame, {0, bottom, cw, cw}) + mean_of(frame, {right, bottom, cw, cw}));
    centre_sum += mean_of(frame, {(frame.cols - mw) / 2, (frame.rows - mw) / 2, mw, mw});
  }
  CameraStats stats;
  stats.frames = static_cast<int>(frames.size());
  for (int c = 0; c < 3; ++c) {
    stats.noise_sd_p10[c] = quantile(window_sd[c], 0.10);
    stats.noise_sd_median[c] = quantile(window_sd[c], 0.50);
  }
  stats.corner_to_centre_y = corners_sum[0] / centre_sum[0];
  stats.corner_cb_shift = (corners_sum[1] - centre_sum[1]) / stats.frames;
  stats.corner_cr_shift = (corners_sum[2] - centre_sum[2]) / stats.frames;
  return stats;
}

}  // namespace autocolor::sim
