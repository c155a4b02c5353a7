#include "core/learning/internal/anchor.hpp"

#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

namespace autocolor::learning::internal {

namespace {
// One axis of a box: pixels [low, high), and whether each edge is the object's own (not cut by the image).
struct Extent {
  double low = 0, high = 0;
  bool low_is_edge = true, high_is_edge = true;
};

Extent extent(int begin, int length, int image_length) {
  return {static_cast<double>(begin), static_cast<double>(begin + length), begin > 0, begin + length < image_length};
}

std::optional<AxisAlignment> align(const Extent& predicted, const Extent& observed, const AnchorOptions& options) {
  const bool low = predicted.low_is_edge && observed.low_is_edge, high = predicted.high_is_edge && observed.high_is_edge;
  AxisAlignment alignment;
  if (low && high) {
    const double scale = (observed.high - observed.low) / (predicted.high - predicted.low);
    // Too small a blob is not the part grown or shrunk but something else (a keeper in a goal's mouth).
    if (scale < options.min_scale) return std::nullopt;
    if (options.max_scale_error && std::abs(scale - 1) > *options.max_scale_error) {
      const double low_shift = observed.low - predicted.low, high_shift = observed.high - predicted.high;
      alignment.offset = std::abs(low_shift) <= std::abs(high_shift) ? low_shift : high_shift;
      return alignment;
    }
    if (scale > options.max_scale) return std::nullopt;
    alignment.scale = scale;
    alignment.offset = observed.low - scale * predicted.low;
  } else if (low) {
    alignment.offset = observed.low - predicted.low;
  } else if (high) {
    alignment.offset = observed.high - predicted.high;
  }
  return alignment;
}
}  // namespace

std::optional<Registration> register_by_anchor(const cv::Mat1b& predicted, const cv::Mat1b& observed,
                                               const AnchorOptions& options) {
  const int predicted_pixels = cv::countNonZero(predicted);
  if (predicted_pixels < options.min_pixels) return std::nullopt;
  const cv::Rect predicted_box = cv::boundingRect(predicted);
  const cv::Point2d predicted_centre(predicted_box.x + 0.5 * predicted_box.width,
                                     predicted_box.y + 0.5 * predicted_box.height);
  const cv::Rect window(predicted_box.x - options.search_px, predicted_box.y - options.search_px,
                        predicted_box.width + 2 * options.search_px, predicted_box.height + 2 * options.search_px);

  cv::Mat1i labels, stats;
  cv::Mat1d centroids;
  const int count = cv::connectedComponentsWithStats(observed, labels, stats, centroids, 8, CV_32S);
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int component = 1; component < count; ++component) {
    const cv::Rect box(stats(component, cv::CC_STAT_LEFT), stats(component, cv::CC_STAT_TOP),
                       stats(component, cv::CC_STAT_WIDTH), stats(component, cv::CC_STAT_HEIGHT));
    const double area_ratio = static_cast<double>(stats(component, cv::CC_STAT_AREA)) / predicted_pixels;
    // Area scales with the square of the size.
    if ((box & window).empty() || area_ratio < 0.5 * options.min_scale * options.min_scale ||
        area_ratio > 1.5 * options.max_scale * options.max_scale)
      continue;
    const double distance = std::hypot(centroids(component, 0) - predicted_centre.x, centroids(component, 1) - predicted_centre.y);
    if (distance < best_distance) best_distance = distance, best = component;
  }
  if (best < 0) return std::nullopt;

  const cv::Rect observed_box(stats(best, cv::CC_STAT_LEFT), stats(best, cv::CC_STAT_TOP),
                              stats(best, cv::CC_STAT_WIDTH), stats(best, cv::CC_STAT_HEIGHT));
  const auto x = align(extent(predicted_box.x, predicted_box.width, predicted.cols),
                       extent(observed_box.x, observed_box.width, observed.cols), options);
  const auto y = align(extent(predicted_box.y, predicted_box.height, predicted.rows),
                       extent(observed_box.y, observed_box.height, observed.rows), options);
  if (!x || !y) return std::nullopt;
  return Registration{*x, *y};
}

cv::Mat1b apply_registration(const cv::Mat1b& mask, const Registration& registration) {
  const cv::Matx23d transform(registration.x.scale, 0, registration.x.offset, 0, registration.y.scale,
                              registration.y.offset);
  cv::Mat1b moved;
  cv::warpAffine(mask, moved, transform, mask.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  return moved;
}

}  // namespace autocolor::learning::internal
