#pragma once
// Eq. 4 over the rows of one region rather than its bounding box: each row from the region's leftmost to its
// rightmost pixel, and of the pixels there those of the region's label and those of no label. Pixels of other
// known colors (a line on the carpet, the carpet seen inside a goal's box) are no color lost; the rows, unlike
// a box, hold nothing beyond the region's outline, which for a surface seen from anywhere (the carpet, a goal's
// faces) changes with the view while its color does not.

#include <span>
#include <vector>

#include "core/color/label.hpp"
#include "core/color/ycbcr.hpp"
#include "core/vision/regions.hpp"

namespace autocolor::vision {

// Columns [begin, end) of one image row.
struct RowSpan {
  int row = 0, begin = 0, end = 0;
};

struct RowCount {
  int labelled = 0, unlabelled = 0;  // in the region's rows: of its label (its own pixels included), of none

  double ratio() const {
    const int total = labelled + unlabelled;
    return total > 0 ? static_cast<double>(labelled) / total : 0.0;
  }
};

// `runs` the extractor's runs, `region` one of its regions, `labels` the image they came from. `rows`, when
// given, receives the region's row spans, top row first (it is cleared first; it allocates only beyond its
// capacity).
RowCount count_region_rows(std::span<const LabelRun> runs, const Region& region, const color::LabelImage& labels,
                           std::vector<RowSpan>* rows = nullptr);

}  // namespace autocolor::vision
