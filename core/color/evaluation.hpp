#pragma once
// How well a color map labels hand-labelled frames: accuracy and per-label precision and recall.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/color/color_map.hpp"
#include "core/color/training.hpp"

namespace autocolor::color {

struct LabelScore {
  std::string name;
  std::size_t support = 0;    // labelled pixels of this label
  std::size_t predicted = 0;  // labelled pixels the map gave this label
  std::size_t correct = 0;    // both
  double recall() const;      // correct / support; NaN when support is 0
  double precision() const;   // correct / predicted; NaN when predicted is 0
};

struct SegmentationScore {
  std::size_t pixels = 0;   // labelled pixels scored
  std::size_t correct = 0;
  double accuracy() const;  // NaN without pixels
  std::vector<LabelScore> per_label;  // in the order of the frames' label names
};

// Map labels are matched to the frames' labels by name; map labels with no such name, and unknown cells,
// count as wrong. Unlabelled pixels (kUnknownLabel) are skipped. Frame labels must be < truth_label_names.size()
// and images the size of their labels (throws std::invalid_argument otherwise).
SegmentationScore evaluate_segmentation(const ColorMap& map, std::span<const LabelledFrame> frames,
                                        std::span<const std::string> truth_label_names);

}  // namespace autocolor::color
