#include "core/vision/regions.hpp"

#include <bit>
#include <cassert>
#include <cstring>
#include <stdexcept>

namespace autocolor::vision {

namespace {
static_assert(std::endian::native == std::endian::little, "run_end reads the first differing byte from the low end");

// The column after the last one, from `x` on, that holds `label`; compares eight pixels at a time.
int run_end(const std::uint8_t* row, int x, int width, std::uint8_t label) {
  const std::uint64_t pattern = 0x0101010101010101ULL * label;
  int end = x + 1;
  while (end + 8 <= width) {
    std::uint64_t word;
    std::memcpy(&word, row + end, sizeof word);
    if (const std::uint64_t differing = word ^ pattern; differing != 0) return end + (std::countr_zero(differing) >> 3);
    end += 8;
  }
  while (end < width && row[end] == label) ++end;
  return end;
}

std::int32_t find_root(std::vector<std::int32_t>& parent, std::int32_t run) {
  while (parent[run] != run) {
    parent[run] = parent[parent[run]];  // path halving
    run = parent[run];
  }
  return run;
}

// Joins two sets so that the root is the earlier run: scanning runs in order then meets each root first.
void unite(std::vector<std::int32_t>& parent, std::int32_t a, std::int32_t b) {
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a < b) parent[b] = a;
  else if (b < a) parent[a] = b;
}
}  // namespace

RegionExtractor::RegionExtractor(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("RegionExtractor: image size must be positive");
  const std::size_t max_runs = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  runs_.reserve(max_runs);
  regions_.reserve(max_runs);
  row_first_run_.resize(static_cast<std::size_t>(height) + 1);
  parent_.resize(max_runs);
  last_run_of_region_.resize(max_runs);
  sum_x2_.resize(max_runs);
  sum_y_.resize(max_runs);
}

void RegionExtractor::extract(const color::LabelImage& labels) {
  assert(labels.cols == width_ && labels.rows == height_);
  encode_runs(labels);
  merge_touching_runs();
  collect_regions();
}

void RegionExtractor::encode_runs(const color::LabelImage& labels) {
  runs_.clear();
  for (int y = 0; y < height_; ++y) {
    row_first_run_[static_cast<std::size_t>(y)] = static_cast<std::int32_t>(runs_.size());
    const std::uint8_t* row = labels.ptr<std::uint8_t>(y);
    for (int x = 0; x < width_;) {
      const std::uint8_t label = row[x];
      const int end = run_end(row, x, width_, label);
      if (label != color::kUnknownLabel) runs_.push_back({y, x, end, label, -1, -1});
      x = end;
    }
  }
  row_first_run_[static_cast<std::size_t>(height_)] = static_cast<std::int32_t>(runs_.size());
}

void RegionExtractor::merge_touching_runs() {
  const auto run_count = static_cast<std::int32_t>(runs_.size());
  for (std::int32_t i = 0; i < run_count; ++i) parent_[static_cast<std::size_t>(i)] = i;
  for (int y = 1; y < height_; ++y) {
    std::int32_t above = row_first_run_[static_cast<std::size_t>(y - 1)];
    const std::int32_t above_end = row_first_run_[static_cast<std::size_t>(y)];
    const std::int32_t here_end = row_first_run_[static_cast<std::size_t>(y + 1)];
    for (std::int32_t here = above_end; here < here_end; ++here) {
      const LabelRun& run = runs_[static_cast<std::size_t>(here)];
      // Runs above that end left of this run's diagonal neighbour touch neither it nor any later run of this row.
      while (above < above_end && runs_[static_cast<std::size_t>(above)].end < run.begin) ++above;
      for (std::int32_t k = above; k < above_end && runs_[static_cast<std::size_t>(k)].begin <= run.end; ++k)
        if (runs_[static_cast<std::size_t>(k)].label == run.label) unite(parent_, k, here);
    }
  }
}

void RegionExtractor::collect_regions() {
  regions_.clear();
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    LabelRun& run = runs_[i];
    const auto root = static_cast<std::size_t>(find_root(parent_, static_cast<std::int32_t>(i)));
    const int length = run.length();
    if (root == i) {
      run.region = static_cast<std::int32_t>(regions_.size());
      regions_.push_back({run.label, 0, run.begin, run.row, run.end - 1, run.row, 0, 0, static_cast<std::int32_t>(i)});
      sum_x2_[static_cast<std::size_t>(run.region)] = 0;
      sum_y_[static_cast<std::size_t>(run.region)] = 0;
    } else {
      run.region = runs_[root].region;  // the root came earlier, so it has its region already
      runs_[static_cast<std::size_t>(last_run_of_region_[static_cast<std::size_t>(run.region)])].next_in_region =
          static_cast<std::int32_t>(i);
    }
    const auto r = static_cast<std::size_t>(run.region);
    last_run_of_region_[r] = static_cast<std::int32_t>(i);
    Region& region = regions_[r];
    region.pixel_count += length;
    if (run.begin < region.min_x) region.min_x = run.begin;
    if (run.end - 1 > region.max_x) region.max_x = run.end - 1;
    region.max_y = run.row;  // runs arrive row by row
    sum_x2_[r] += static_cast<std::int64_t>(length) * (run.begin + run.end - 1);
    sum_y_[r] += static_cast<std::int64_t>(length) * run.row;
  }
  for (std::size_t r = 0; r < regions_.size(); ++r) {
    Region& region = regions_[r];
    region.centroid_x = 0.5 * static_cast<double>(sum_x2_[r]) / region.pixel_count;
    region.centroid_y = static_cast<double>(sum_y_[r]) / region.pixel_count;
  }
}

}  // namespace autocolor::vision
