#include "core/vision/regions.hpp"

#include <algorithm>
#include <random>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "tests/support/label_scene.hpp"

namespace autocolor::vision {
namespace {

// What both extractors report about a region, in a canonical order for comparison.
using RegionKey = std::tuple<int, int, int, int, int, int, double, double>;  // label, area, box, centroid

std::vector<RegionKey> keys_of(std::span<const Region> regions) {
  std::vector<RegionKey> keys;
  for (const Region& r : regions)
    keys.emplace_back(r.label, r.pixel_count, r.min_x, r.min_y, r.width(), r.height(), r.centroid_x, r.centroid_y);
  std::sort(keys.begin(), keys.end());
  return keys;
}

// The oracle: OpenCV's connected components with statistics, run once per label, 8-connectivity.
std::vector<RegionKey> opencv_regions(const color::LabelImage& labels) {
  std::vector<RegionKey> keys;
  cv::Mat1i components, stats;
  cv::Mat1d centroids;
  for (int label = 0; label < color::kUnknownLabel; ++label) {
    const cv::Mat1b mask = labels == label;
    const int count = cv::connectedComponentsWithStats(mask, components, stats, centroids, 8, CV_32S);
    for (int c = 1; c < count; ++c)
      keys.emplace_back(label, stats(c, cv::CC_STAT_AREA), stats(c, cv::CC_STAT_LEFT), stats(c, cv::CC_STAT_TOP),
                        stats(c, cv::CC_STAT_WIDTH), stats(c, cv::CC_STAT_HEIGHT), centroids(c, 0), centroids(c, 1));
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

void expect_same_regions(const std::vector<RegionKey>& ours, const std::vector<RegionKey>& theirs) {
  ASSERT_EQ(ours.size(), theirs.size());
  for (std::size_t i = 0; i < ours.size(); ++i) {
    EXPECT_EQ(std::get<0>(ours[i]), std::get<0>(theirs[i]));
    EXPECT_EQ(std::get<1>(ours[i]), std::get<1>(theirs[i]));
    EXPECT_EQ(std::get<2>(ours[i]), std::get<2>(theirs[i]));
    EXPECT_EQ(std::get<3>(ours[i]), std::get<3>(theirs[i]));
    EXPECT_EQ(std::get<4>(ours[i]), std::get<4>(theirs[i]));
    EXPECT_EQ(std::get<5>(ours[i]), std::get<5>(theirs[i]));
    EXPECT_NEAR(std::get<6>(ours[i]), std::get<6>(theirs[i]), 1e-9);
    EXPECT_NEAR(std::get<7>(ours[i]), std::get<7>(theirs[i]), 1e-9);
  }
}

// Random blobs of random labels over salt noise, with unknown pixels: many touching, nested and diagonal regions.
color::LabelImage random_label_image(std::mt19937_64& rng, int width, int height) {
  color::LabelImage image(height, width, color::kUnknownLabel);
  std::uniform_int_distribution<int> label(0, 7), x(0, width - 1), y(0, height - 1), size(1, 40);
  for (int i = 0; i < 30; ++i) {
    const cv::Scalar value(label(rng));
    if (i % 2 == 0) cv::rectangle(image, cv::Rect(x(rng), y(rng), size(rng), size(rng)), value, cv::FILLED);
    else cv::circle(image, {x(rng), y(rng)}, size(rng) / 2, value, cv::FILLED);
  }
  std::uniform_real_distribution<double> unit(0, 1);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const double p = unit(rng);
      if (p < 0.05) image(v, u) = static_cast<std::uint8_t>(label(rng));
      else if (p < 0.08) image(v, u) = color::kUnknownLabel;
    }
  return image;
}

TEST(RegionExtractor, MatchesOpenCvConnectedComponentsOnRandomImages) {
  std::mt19937_64 rng(4);
  RegionExtractor extractor(208, 160);
  for (int trial = 0; trial < 20; ++trial) {
    const color::LabelImage image = random_label_image(rng, 208, 160);
    extractor.extract(image);
    expect_same_regions(keys_of(extractor.regions()), opencv_regions(image));
  }
}

TEST(RegionExtractor, MatchesOpenCvOnOddSizesAndUniformImages) {
  std::mt19937_64 rng(5);
  for (const auto& [width, height] : std::vector<std::pair<int, int>>{{1, 1}, {7, 3}, {9, 17}, {65, 2}}) {
    RegionExtractor extractor(width, height);
    const color::LabelImage image = random_label_image(rng, width, height);
    extractor.extract(image);
    expect_same_regions(keys_of(extractor.regions()), opencv_regions(image));
    const color::LabelImage uniform(height, width, std::uint8_t{3});
    extractor.extract(uniform);
    ASSERT_EQ(extractor.regions().size(), 1u);
    EXPECT_EQ(extractor.regions()[0].pixel_count, width * height);
  }
}

TEST(RegionExtractor, MatchesOpenCvOnRenderedFieldScene) {
  const world::FieldStructure field = test::legged_league_field();
  const world::CameraIntrinsics intrinsics;
  const auto scene =
      test::render_label_scene(field, intrinsics, world::camera_pose({-500, 300, 0.9}, {0.1, -0.15}));
  RegionExtractor extractor(intrinsics.width, intrinsics.height);
  extractor.extract(scene.labels);
  expect_same_regions(keys_of(extractor.regions()), opencv_regions(scene.labels));
}

TEST(RegionExtractor, DiagonalNeighboursJoinUnderEightConnectivity) {
  color::LabelImage image(3, 3, color::kUnknownLabel);
  image(0, 0) = image(1, 1) = image(2, 2) = 1;
  image(0, 2) = 2;
  RegionExtractor extractor(3, 3);
  extractor.extract(image);
  ASSERT_EQ(extractor.regions().size(), 2u);
  EXPECT_EQ(extractor.regions()[0].pixel_count, 3);
  EXPECT_EQ(extractor.regions()[0].label, 1);
  EXPECT_DOUBLE_EQ(extractor.regions()[0].centroid_x, 1.0);
}

TEST(RegionExtractor, RunsOfARegionCoverItsPixelsRowByRow) {
  std::mt19937_64 rng(6);
  const color::LabelImage image = random_label_image(rng, 208, 160);
  RegionExtractor extractor(208, 160);
  extractor.extract(image);
  for (std::size_t r = 0; r < extractor.regions().size(); ++r) {
    const Region& region = extractor.regions()[r];
    int pixels = 0, previous_row = region.min_y;
    for (std::int32_t i = region.first_run; i >= 0; i = extractor.runs()[static_cast<std::size_t>(i)].next_in_region) {
      const LabelRun& run = extractor.runs()[static_cast<std::size_t>(i)];
      EXPECT_EQ(run.region, static_cast<std::int32_t>(r));
      EXPECT_EQ(run.label, region.label);
      EXPECT_GE(run.row, previous_row);
      previous_row = run.row;
      for (int x = run.begin; x < run.end; ++x) EXPECT_EQ(image(run.row, x), region.label);
      pixels += run.length();
    }
    EXPECT_EQ(pixels, region.pixel_count);
    EXPECT_EQ(previous_row, region.max_y);
  }
}

}  // namespace
}  // namespace autocolor::vision
