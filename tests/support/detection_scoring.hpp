#pragma once
// Scoring an object recognizer against per-pixel ground truth: how much of each object a frame shows, which
// objects it must find, and which detections are true (the first of a visible object) or false.

#include <array>
#include <cstddef>
#include <map>
#include <vector>

#include "core/color/label.hpp"
#include "core/color/ycbcr.hpp"
#include "core/vision/objects.hpp"
#include "core/world/field.hpp"

namespace autocolor::test {

// One object in one frame: the visible pixels of each of its (first two) colored bands, and whether it
// touches the image border.
struct Visibility {
  std::array<int, 2> band_pixels{};
  bool clipped = false;
};

// `object_at(v, u)`: the index into field.objects of the object pixel (u, v) shows, or -1 for none.
template <typename ObjectAt>
std::vector<Visibility> visibility_of(const world::FieldStructure& field, const color::LabelImage& labels,
                                      ObjectAt object_at) {
  std::vector<Visibility> visible(field.objects.size());
  for (int v = 0; v < labels.rows; ++v)
    for (int u = 0; u < labels.cols; ++u) {
      const int object = object_at(v, u);
      if (object < 0) continue;
      const auto index = static_cast<std::size_t>(object);
      const auto& bands = field.objects[index].bands;
      for (std::size_t b = 0; b < bands.size() && b < 2; ++b)
        if (labels(v, u) == color::label_of(bands[b].color)) ++visible[index].band_pixels[b];
      if (u == 0 || v == 0 || u == labels.cols - 1 || v == labels.rows - 1) visible[index].clipped = true;
    }
  return visible;
}

// Enough of every colored band in view for the recognizer to find the object.
inline bool shows_every_band(const world::FieldObject& object, const Visibility& visibility) {
  const int needed = object.kind == world::ObjectKind::Goal ? 60 : 12;
  for (std::size_t b = 0; b < object.bands.size() && b < 2; ++b)
    if (visibility.band_pixels[b] < needed) return false;
  return true;
}

// Counts of one object kind; a test's per-kind statistics derive from it.
struct DetectionCounts {
  int detectable = 0, found = 0, detections = 0, false_detections = 0;
  double precision() const { return detections ? 1.0 - static_cast<double>(false_detections) / detections : 1.0; }
  double recall() const { return detectable ? static_cast<double>(found) / detectable : 1.0; }
};

// Adds one frame to `stats`. `must_find(object, visibility)` says whether an object counts as detectable;
// `measure(detection, object, stats_of_kind)` sees each true detection of an object that is not clipped
// (the range of a clipped object is only a lower bound).
template <typename Stats, typename MustFind, typename Measure>
void score_detections(const world::FieldStructure& field, const std::vector<vision::Detection>& detections,
                      const std::vector<Visibility>& visible, std::map<world::ObjectKind, Stats>& stats,
                      MustFind must_find, Measure measure) {
  std::vector<bool> found(field.objects.size(), false);
  for (const vision::Detection& detection : detections) {
    const auto index = static_cast<std::size_t>(detection.object_index);
    const world::FieldObject& object = field.objects[index];
    Stats& kind = stats[object.kind];
    ++kind.detections;
    const bool any_visible = visible[index].band_pixels[0] + visible[index].band_pixels[1] > 0;
    if (!any_visible || found[index]) {
      ++kind.false_detections;
      continue;
    }
    found[index] = true;
    if (!detection.clipped && !visible[index].clipped) measure(detection, object, kind);
  }
  for (std::size_t o = 0; o < field.objects.size(); ++o) {
    if (!must_find(field.objects[o], visible[o])) continue;
    Stats& kind = stats[field.objects[o].kind];
    ++kind.detectable;
    kind.found += found[o];
  }
}

}  // namespace autocolor::test
