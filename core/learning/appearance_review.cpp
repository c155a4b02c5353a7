#include "core/learning/appearance_review.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

namespace autocolor::learning {

std::string ReviewOptions::validation_error() const {
  if (max_margin_px < 0) return "max_margin_px must be >= 0";
  if (!(max_coverage >= 0 && max_coverage <= 1)) return "max_coverage must lie in [0, 1]";
  if (!(max_hue_deg >= 0 && max_hue_deg <= 180)) return "max_hue_deg must lie in [0, 180]";
  if (!(min_chroma_ratio > 0 && max_chroma_ratio >= min_chroma_ratio)) return "chroma ratios must satisfy 0 < min <= max";
  if (!(min_chroma >= 0)) return "min_chroma must be >= 0";
  if (max_appearances < 1 || samples_per_appearance < 2) return "max_appearances must be >= 1, samples_per_appearance >= 2";
  if (closing_looks < 0 || closing_headings < 0 || !(min_expected_samples >= 0) || !(sight_tolerance_rad >= 0))
    return "closing_looks, closing_headings, min_expected_samples and sight_tolerance_rad must be >= 0";
  for (double range : ranges_mm)
    if (!(range > 0)) return "ranges_mm must be > 0";
  return {};
}

namespace {

// The samples' median (Cb, Cr) less grey.
cv::Vec2d median_chroma(std::span<const cv::Vec3b> samples) {
  assert(!samples.empty());
  cv::Vec2d median;
  std::vector<int> values(samples.size());
  for (int channel = 1; channel <= 2; ++channel) {
    std::transform(samples.begin(), samples.end(), values.begin(), [channel](const cv::Vec3b& s) { return s[channel]; });
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    median[channel - 1] = *middle - 128.0;
  }
  return median;
}

}  // namespace

AppearanceCheck check_appearance(const ExtractionResult& view, FieldColor color, const color::ColorMap& map,
                                 std::span<const cv::Vec3b> learned, const ReviewOptions& options) {
  assert(view.ok() && !view.samples.empty() && !learned.empty());
  AppearanceCheck check;
  check.registered = (view.anchored || view.blob_registered) &&
                     std::max(view.margin_x_px, view.margin_y_px) <= options.max_margin_px;
  const color::Label label = color::label_of(color);
  const auto called = std::count_if(view.samples.begin(), view.samples.end(),
                                    [&](const cv::Vec3b& pixel) { return map.lookup(pixel) == label; });
  check.coverage = static_cast<double>(called) / static_cast<double>(view.samples.size());
  const cv::Vec2d seen = median_chroma(view.samples), first = median_chroma(learned);
  const double seen_norm = cv::norm(seen), first_norm = cv::norm(first);
  const bool hued = seen_norm >= options.min_chroma && first_norm >= options.min_chroma;
  if (hued) {
    const double cosine = std::clamp(seen.dot(first) / (seen_norm * first_norm), -1.0, 1.0);
    check.hue_difference_deg = std::acos(cosine) * 180 / std::numbers::pi;
    check.chroma_ratio = seen_norm / first_norm;
  }
  check.new_appearance = check.registered && check.coverage <= options.max_coverage && hued &&
                         check.hue_difference_deg <= options.max_hue_deg &&
                         check.chroma_ratio >= options.min_chroma_ratio && check.chroma_ratio <= options.max_chroma_ratio;
  std::ostringstream message;
  message << view.samples.size() << " samples, " << std::lround(100 * check.coverage) << "% already called "
          << color::name_of(color);
  if (hued)
    message << ", hue " << std::lround(check.hue_difference_deg) << " deg off, chroma x" << std::round(100 * check.chroma_ratio) / 100;
  if (!check.registered) message << ", not registered by a band or its own blob within " << options.max_margin_px << " px";
  check.message = message.str();
  return check;
}

}  // namespace autocolor::learning
