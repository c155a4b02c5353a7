#include "core/vision/row_coverage.hpp"

#include <cassert>
#include <cstdint>

namespace autocolor::vision {

RowCount count_region_rows(std::span<const LabelRun> runs, const Region& region, const color::LabelImage& labels,
                           std::vector<RowSpan>* rows) {
  if (rows) rows->clear();
  RowCount count{region.pixel_count, 0};
  // The runs come top row first, left to right within a row: only the gaps between two runs of one row hold
  // pixels that are not the region's.
  RowSpan span{-1, 0, 0};
  for (std::int32_t index = region.first_run; index >= 0;) {
    const LabelRun& run = runs[static_cast<std::size_t>(index)];
    index = run.next_in_region;
    if (run.row != span.row) {
      if (rows && span.row >= 0) rows->push_back(span);
      span = {run.row, run.begin, run.end};
      continue;
    }
    assert(run.begin >= span.end);
    const std::uint8_t* row = labels.ptr<std::uint8_t>(run.row);
    for (int x = span.end; x < run.begin; ++x) {
      count.labelled += row[x] == region.label;
      count.unlabelled += row[x] == color::kUnknownLabel;
    }
    span.end = run.end;
  }
  if (rows && span.row >= 0) rows->push_back(span);
  return count;
}

}  // namespace autocolor::vision
