#include "core/agent/minor_change.hpp"

#include <algorithm>
#include <cmath>

namespace autocolor::agent {

std::string MinorChangeOptions::validation_error() const {
  if (window_frames < 1) return "window_frames must be >= 1";
  if (!(trigger_share >= 0 && trigger_share < 1)) return "trigger_share must be in [0, 1)";
  if (!(threshold_share > 0 && threshold_share <= 1)) return "threshold_share must be in (0, 1]";
  if (reference_frames < 1) return "reference_frames must be >= 1";
  if (!(region_margin >= 0 && region_margin < 0.5)) return "region_margin must be in [0, 0.5)";
  if (max_samples < static_cast<std::size_t>(window_frames)) return "max_samples must be >= window_frames";
  if (min_samples < 2 || min_samples > max_samples) return "min_samples must be in [2, max_samples]";
  return {};
}

cv::Rect inner_region(const cv::Rect& box, double margin, const cv::Size& image) {
  const int dx = static_cast<int>(std::floor(margin * box.width));
  const int dy = static_cast<int>(std::floor(margin * box.height));
  cv::Rect inner(box.x + dx, box.y + dy, std::max(1, box.width - 2 * dx), std::max(1, box.height - 2 * dy));
  return inner & cv::Rect(0, 0, image.width, image.height);
}

MinorChangeDetector::MinorChangeDetector(const MinorChangeOptions& options) : options_(options) {
  for (ColorWindow& window : colors_) {
    window.below.assign(static_cast<std::size_t>(options_.window_frames), 0);
    window.samples.reserve(options_.max_samples);
  }
  changed_.reserve(color::kFieldColorCount);
  spans_.reserve(kMaxSpans);
}

double MinorChangeDetector::ratio_share(std::size_t key, double ratio) {
  if (key >= references_.size()) references_.resize(key + 1);
  return reference_share(references_[key], ratio);
}

double MinorChangeDetector::reference_share(BandReference& reference, double ratio) const {
  if (reference.sightings < options_.reference_frames) {
    reference.ratio_sum += ratio;
    ++reference.sightings;
    return -1;
  }
  const double mean = reference.ratio_sum / reference.sightings;
  return mean > 0 ? ratio / mean : 1.0;
}

void MinorChangeDetector::collect(ColorWindow& window, const color::YccImage& frame, const color::LabelImage& labels,
                                  std::span<const vision::RowSpan> spans, color::Label label) const {
  std::size_t area = 0;
  for (const vision::RowSpan& span : spans) area += static_cast<std::size_t>(span.end - span.begin);
  if (area == 0) return;
  const std::size_t budget = options_.max_samples / static_cast<std::size_t>(options_.window_frames);
  const std::size_t stride = std::max<std::size_t>(1, area / budget);
  // Every stride-th pixel of the spans read as one sequence, so the samples spread over all of them.
  std::size_t position = 0;  // of the span's first pixel in that sequence
  for (const vision::RowSpan& span : spans) {
    const std::size_t first = (stride - position % stride) % stride;
    position += static_cast<std::size_t>(span.end - span.begin);
    for (int col = span.begin + static_cast<int>(first); col < span.end; col += static_cast<int>(stride)) {
      const color::Label pixel_label = labels(span.row, col);
      if (pixel_label != label && pixel_label != color::kUnknownLabel) continue;
      if (window.samples.size() < options_.max_samples) {
        window.samples.push_back(frame(span.row, col));
      } else {
        window.samples[window.next_sample] = frame(span.row, col);
        window.next_sample = (window.next_sample + 1) % options_.max_samples;
      }
    }
  }
}

void MinorChangeDetector::collect_box(ColorWindow& window, const color::YccImage& frame,
                                      const color::LabelImage& labels, const cv::Rect& box, color::Label label) {
  const cv::Rect region = inner_region(box, options_.region_margin, frame.size());
  spans_.clear();
  for (int row = region.y; row < region.y + region.height; ++row) spans_.push_back({row, region.x, region.br().x});
  collect(window, frame, labels, spans_, label);
}

void MinorChangeDetector::collect_carpet(ColorWindow& window, const color::YccImage& frame,
                                         const color::LabelImage& labels, const vision::CarpetObservation& carpet) {
  // The rows shrunk as a band's box is: the margin of their count off the top and bottom, of each row's width
  // off its ends (the carpet's edge mixes in the wall, a line's edge the line).
  const auto count = static_cast<int>(carpet.rows.size());
  const int skip = static_cast<int>(std::floor(options_.region_margin * count));
  spans_.clear();
  for (int i = skip; i < count - skip; ++i) {
    const vision::RowSpan& row = carpet.rows[static_cast<std::size_t>(i)];
    const int cut = static_cast<int>(std::floor(options_.region_margin * (row.end - row.begin)));
    if (row.end - row.begin > 2 * cut) spans_.push_back({row.row, row.begin + cut, row.end - cut});
  }
  collect(window, frame, labels, spans_, color::label_of(FieldColor::Green));
}

void MinorChangeDetector::push(ColorWindow& window, bool below) {
  const int n = options_.window_frames;
  if (window.filled == n) window.below_count -= window.below[static_cast<std::size_t>(window.next)];
  window.below[static_cast<std::size_t>(window.next)] = below;
  window.below_count += below;
  window.next = (window.next + 1) % n;
  window.filled = std::min(window.filled + 1, n);
}

std::span<const FieldColor> MinorChangeDetector::observe(const color::YccImage& frame, const color::LabelImage& labels,
                                                         const vision::FrameObjects& objects) {
  changed_.clear();
  share_sum_.fill(0);
  share_count_.fill(0);
  for (const vision::Detection& detection : objects.detections) {
    const auto bands = detection.coverage();
    for (std::size_t b = 0; b < bands.size(); ++b) {
      const vision::ColorCoverage& band = bands[b];
      if (band.counted_pixels <= 0) continue;
      const double share = ratio_share(static_cast<std::size_t>(detection.object_index) * 2 + b, band.ratio());
      if (share < 0) continue;  // still measuring this band's reference
      const color::Label label = color::label_of(band.color);
      share_sum_[label] += share;
      ++share_count_[label];
      collect_box(colors_[label], frame, labels, band.box, label);
    }
  }
  const vision::CarpetObservation& carpet = objects.carpet;
  if (options_.track_carpet && carpet.counted.labelled > 0) {
    const double share = reference_share(carpet_reference_, carpet.ratio());
    if (share >= 0) {
      const color::Label label = color::label_of(FieldColor::Green);
      share_sum_[label] += share;
      ++share_count_[label];
      collect_carpet(colors_[label], frame, labels, carpet);
    }
  }
  for (std::size_t label = 0; label < color::kFieldColorCount; ++label) {
    ColorWindow& window = colors_[label];
    if (share_count_[label] == 0) {
      window.state.last_ratio_share = 0;
      continue;
    }
    const double share = share_sum_[label] / share_count_[label];
    push(window, share < options_.threshold_share);
    window.state = {share, window.filled, window.below_count, window.samples.size()};
    const bool consistently_below = window.filled == options_.window_frames &&
                                    window.below_count > options_.trigger_share * options_.window_frames;
    if (consistently_below && window.samples.size() >= options_.min_samples)
      changed_.push_back(static_cast<FieldColor>(label));
  }
  return changed_;
}

std::span<const cv::Vec3b> MinorChangeDetector::samples(FieldColor color) const {
  return colors_[color::label_of(color)].samples;
}

void MinorChangeDetector::consume(FieldColor color) {
  ColorWindow& window = colors_[color::label_of(color)];
  std::fill(window.below.begin(), window.below.end(), 0);
  window.next = window.filled = window.below_count = 0;
  window.samples.clear();
  window.next_sample = 0;
  window.state = {};
}

void MinorChangeDetector::reset() {
  references_.clear();
  carpet_reference_ = {};
  for (std::size_t label = 0; label < color::kFieldColorCount; ++label) consume(static_cast<FieldColor>(label));
}

}  // namespace autocolor::agent
