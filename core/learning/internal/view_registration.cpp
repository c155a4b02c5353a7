#include "core/learning/internal/view_registration.hpp"

#include <opencv2/core.hpp>

namespace autocolor::learning::internal {

namespace {
constexpr std::uint8_t kOther = 255;

// Share of agreeing pixels between the window of `predicted` and the window moved by `shift` in `observed`,
// over the part of the window both images cover.
double agreement(const cv::Mat1b& predicted, const cv::Mat1b& observed, const cv::Rect& window, cv::Point shift) {
  const cv::Rect image(0, 0, observed.cols, observed.rows);
  const cv::Rect moved = (window + shift) & image;
  const cv::Rect source = moved - shift;
  if (moved.area() == 0) return 0;
  cv::Mat1b equal;
  cv::compare(predicted(source), observed(moved), equal, cv::CMP_EQ);
  return static_cast<double>(cv::countNonZero(equal)) / moved.area();
}
}  // namespace

std::optional<cv::Point> register_view(const cv::Mat1b& predicted, const cv::Mat1b& observed, const cv::Rect& target,
                                       const ViewRegistrationOptions& options) {
  const cv::Rect image(0, 0, predicted.cols, predicted.rows);
  const int reach_x = options.max_shift_x_px + options.context_px, reach_y = options.max_shift_y_px + options.context_px;
  const cv::Rect window = cv::Rect(target.x - reach_x, target.y - reach_y, target.width + 2 * reach_x,
                                   target.height + 2 * reach_y) & image;
  cv::Mat1b known;
  cv::compare(predicted(window), kOther, known, cv::CMP_NE);
  if (cv::countNonZero(known) < options.min_known_share * window.area()) return std::nullopt;

  double best_score = agreement(predicted, observed, window, {0, 0}), score_sum = 0;
  int scores = 0;
  cv::Point best(0, 0);
  // Coarse (every second pixel), then the neighbours of the coarse best.
  for (int dy = -options.max_shift_y_px; dy <= options.max_shift_y_px; dy += 2)
    for (int dx = -options.max_shift_x_px; dx <= options.max_shift_x_px; dx += 2) {
      const double score = agreement(predicted, observed, window, {dx, dy});
      score_sum += score, ++scores;
      if (score > best_score) best_score = score, best = {dx, dy};
    }
  const cv::Point coarse = best;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (const double score = agreement(predicted, observed, window, coarse + cv::Point(dx, dy)); score > best_score)
        best_score = score, best = coarse + cv::Point(dx, dy);
  // A flat score (a uniform carpet, nothing but background) says nothing about the shift.
  if (best_score - score_sum / scores < options.min_gain) return std::nullopt;
  return best;
}

}  // namespace autocolor::learning::internal
