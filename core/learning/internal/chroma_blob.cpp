#include "core/learning/internal/chroma_blob.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace autocolor::learning::internal {

namespace {

struct Chroma {
  double cb = 0, cr = 0;
  double length() const { return std::hypot(cb, cr); }
};

Chroma chroma_of(const cv::Vec3b& pixel) { return {pixel[1] - 128.0, pixel[2] - 128.0}; }

double median(std::vector<double>& values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

class ChromaMatch {
 public:
  ChromaMatch(const Chroma& reference, const ChromaBlobOptions& options)
      : reference_(reference), length_(reference.length()), cos_max_angle_(std::cos(options.max_angle_rad)),
        options_(options) {}

  bool operator()(const cv::Vec3b& pixel) const {
    const Chroma c = chroma_of(pixel);
    const double length = c.length();
    if (length < options_.min_length_share * length_ || length > options_.max_length_share * length_) return false;
    return (c.cb * reference_.cb + c.cr * reference_.cr) >= cos_max_angle_ * length * length_;
  }

 private:
  Chroma reference_;
  double length_, cos_max_angle_;
  const ChromaBlobOptions& options_;
};

}  // namespace

std::optional<cv::Mat1b> chroma_blob(const color::YccImage& frame, const cv::Mat1b& region, const cv::Mat1b& allowed,
                                     const ChromaBlobOptions& options) {
  const cv::Rect box = cv::boundingRect(region);
  if (box.empty()) return std::nullopt;
  const int core_width = std::max(1, static_cast<int>(std::lround(options.core_share * box.width)));
  const int core_height = std::max(1, static_cast<int>(std::lround(options.core_share * box.height)));
  const cv::Rect core_box(box.x + (box.width - core_width) / 2, box.y + (box.height - core_height) / 2, core_width,
                          core_height);
  // The core's pixels that are not a known color; the others count against its agreement below (a core
  // mostly on a known color means the prediction is off, and its few other pixels are that color's shadow).
  std::vector<cv::Vec3b> core;
  std::size_t core_pixels = 0;
  for (int v = core_box.y; v < core_box.br().y; ++v)
    for (int u = core_box.x; u < core_box.br().x; ++u) {
      if (!region(v, u)) continue;
      ++core_pixels;
      if (allowed(v, u)) core.push_back(frame(v, u));
    }
  if (core.empty()) return std::nullopt;

  std::vector<double> cb, cr;
  for (const cv::Vec3b& pixel : core) {
    cb.push_back(chroma_of(pixel).cb);
    cr.push_back(chroma_of(pixel).cr);
  }
  const Chroma reference{median(cb), median(cr)};
  if (reference.length() < options.min_saturation) return std::nullopt;
  const ChromaMatch matches(reference, options);
  const auto agreeing = std::count_if(core.begin(), core.end(), matches);
  if (static_cast<double>(agreeing) < options.min_core_agreement * static_cast<double>(core_pixels)) return std::nullopt;

  cv::Mat1b blob(frame.size(), static_cast<std::uint8_t>(0));
  for (int v = 0; v < frame.rows; ++v)
    for (int u = 0; u < frame.cols; ++u)
      if (allowed(v, u) && matches(frame(v, u))) blob(v, u) = 255;
  return blob;
}

}  // namespace autocolor::learning::internal
