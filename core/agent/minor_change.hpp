#pragma once
// minorChange() of Algorithm 1 line 7 (paper eq. 4): per detected object and color band the share of its
// color (vision::ColorCoverage: over a band's box, over a goal's or the carpet's rows), compared with the
// share measured when the map was adopted; a color whose share is below its threshold in more than 60% of N
// consecutive frames that saw it has changed. The pixels the structure says have that color (the band box
// shrunk by a margin, labelled that color or unknown) are collected meanwhile: they are minorUpdate()'s new
// observation.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "core/color/label.hpp"
#include "core/color/ycbcr.hpp"
#include "core/vision/objects.hpp"

namespace autocolor::agent {

using color::FieldColor;

struct MinorChangeOptions {
  int window_frames = 15;          // N: the last N frames that saw the color (0.5 s at 30 Hz while it is in view)
  double trigger_share = 0.6;      // more than this share of the window below threshold is a change
  // changeThreshold of eq. 4 = this × the band's reference ratio (its mean ratio over the first
  // `reference_frames` sightings after a map was adopted: the ratio "when the color was learned").
  double threshold_share = 0.85;
  int reference_frames = 10;
  double region_margin = 0.2;      // the band box loses this share of its width and height on each side
  std::size_t min_samples = 60;    // a change is reported only once this many pixels were collected
  // Per color, the pixels of the last N sightings: each frame adds at most max_samples / N of its region's
  // pixels (evenly spaced), into a ring, so the new observation is the light of the last N frames only.
  std::size_t max_samples = 3000;
  bool track_carpet = true;        // green from the carpet's largest region (eq. 4 over its rows)

  std::string validation_error() const;  // empty when valid
};

// One color's eq.-4 state, for display and tests.
struct ColorChangeState {
  double last_ratio_share = 0;  // the last frame's mean ratio / reference over the color's bands (0 when unseen)
  int frames_in_window = 0;
  int frames_below = 0;
  std::size_t samples = 0;
};

// Not thread-safe. Allocates nothing after construction except when references_ grows to a new object index.
class MinorChangeDetector {
 public:
  explicit MinorChangeDetector(const MinorChangeOptions& options = {});

  // One frame: `labels` is the segmentation `objects` came from; `frame` the image (for the pixels).
  // Returns the colors that changed in this frame (their samples() are ready for minorUpdate()).
  std::span<const FieldColor> observe(const color::YccImage& frame, const color::LabelImage& labels,
                                      const vision::FrameObjects& objects);

  // The pixels collected for `color` since its last change (or reset).
  std::span<const cv::Vec3b> samples(FieldColor color) const;
  // After a minor update of `color`: its window and samples start afresh; its reference ratios stay.
  void consume(FieldColor color);
  // After another map was adopted: references are measured again.
  void reset();

  const ColorChangeState& state(FieldColor color) const { return colors_[color::label_of(color)].state; }
  const MinorChangeOptions& options() const { return options_; }

 private:
  // Reference ratio of one band of one object (key: object index × 2 + band; the carpet has its own key).
  struct BandReference {
    double ratio_sum = 0;
    int sightings = 0;
  };
  struct ColorWindow {
    std::vector<char> below;  // ring of the last window_frames sightings
    int next = 0, filled = 0, below_count = 0;
    std::vector<cv::Vec3b> samples;  // a ring of max_samples once full
    std::size_t next_sample = 0;
    ColorChangeState state;
  };
  // Returns ratio / reference, or a negative value while the reference is still being measured.
  double ratio_share(std::size_t key, double ratio);
  double reference_share(BandReference& reference, double ratio) const;
  // Adds evenly spaced pixels of the spans that are labelled `label` or unknown to the window's samples.
  void collect(ColorWindow& window, const color::YccImage& frame, const color::LabelImage& labels,
               std::span<const vision::RowSpan> spans, color::Label label) const;
  void collect_box(ColorWindow& window, const color::YccImage& frame, const color::LabelImage& labels,
                   const cv::Rect& box, color::Label label);
  void collect_carpet(ColorWindow& window, const color::YccImage& frame, const color::LabelImage& labels,
                      const vision::CarpetObservation& carpet);
  void push(ColorWindow& window, bool below);

  MinorChangeOptions options_;
  std::vector<BandReference> references_;  // grows with the object indices seen
  BandReference carpet_reference_;
  std::array<ColorWindow, color::kFieldColorCount> colors_;
  std::array<double, color::kFieldColorCount> share_sum_{};
  std::array<int, color::kFieldColorCount> share_count_{};
  std::vector<FieldColor> changed_;
  static constexpr std::size_t kMaxSpans = 1024;  // rows of one region; reserved so a frame allocates nothing
  std::vector<vision::RowSpan> spans_;
};

// The band box shrunk by `margin` of its size on each side (at least one pixel remains), within the image.
cv::Rect inner_region(const cv::Rect& box, double margin, const cv::Size& image);

}  // namespace autocolor::agent
