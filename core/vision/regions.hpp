#pragma once
// Connected regions of every label of a segmented frame at once: run-length encoding of each row, then a
// union-find over runs of the same label that touch (8-connectivity: diagonal neighbours join).
// Pixels labelled kUnknownLabel belong to no region.

#include <cstdint>
#include <span>
#include <vector>

#include <opencv2/core/types.hpp>

#include "core/color/label.hpp"
#include "core/color/ycbcr.hpp"

namespace autocolor::vision {

// A horizontal stretch of one label in one row: columns [begin, end).
struct LabelRun {
  std::int32_t row = 0;
  std::int32_t begin = 0, end = 0;
  color::Label label = color::kUnknownLabel;
  std::int32_t region = -1;        // index into RegionExtractor::regions()
  std::int32_t next_in_region = -1;  // the region's next run (in row order), -1 after its last

  int length() const { return end - begin; }
};

// One 8-connected region of one label. Coordinates are pixel indices (column x, row y), as in OpenCV.
struct Region {
  color::Label label = color::kUnknownLabel;
  int pixel_count = 0;
  int min_x = 0, min_y = 0, max_x = 0, max_y = 0;  // inclusive bounding box
  double centroid_x = 0, centroid_y = 0;          // mean pixel index
  std::int32_t first_run = -1;                    // its runs, top row first, linked by LabelRun::next_in_region

  int width() const { return max_x - min_x + 1; }
  int height() const { return max_y - min_y + 1; }
  cv::Rect box() const { return {min_x, min_y, width(), height()}; }
};

// Owns its scratch memory: sized for the worst case at construction, so extract() never allocates.
// Not thread-safe; one per pipeline. Copyable and movable (copies its buffers).
class RegionExtractor {
 public:
  RegionExtractor(int width, int height);

  // Replaces regions() and runs() with those of `labels` (which must have the constructed size).
  void extract(const color::LabelImage& labels);

  std::span<const Region> regions() const { return regions_; }
  std::span<const LabelRun> runs() const { return runs_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void encode_runs(const color::LabelImage& labels);
  void merge_touching_runs();
  void collect_regions();

  int width_, height_;
  std::vector<LabelRun> runs_;
  std::vector<std::int32_t> row_first_run_;  // runs of row r are [row_first_run_[r], row_first_run_[r + 1])
  std::vector<std::int32_t> parent_;         // union-find over runs; a root is its set's first run
  std::vector<std::int32_t> last_run_of_region_;
  std::vector<std::int64_t> sum_x2_, sum_y_;  // twice the sum of columns (integral), sum of rows
  std::vector<Region> regions_;
};

}  // namespace autocolor::vision
