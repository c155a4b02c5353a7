#include "core/color/color_map.hpp"

#include <cmath>

#include <opencv2/core.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/color_samples.hpp"

namespace autocolor::color {
namespace {

using testing::gaussian_pixels;
using testing::isotropic;

GaussianModel gaussian(const Eigen::Vector3d& mean, const Eigen::Matrix3d& covariance) {
  GaussianModel model;
  model.mean = mean;
  model.covariance = covariance;
  model.sample_count = 1000;
  return model;
}

// Four Gaussians (one correlated, one broad) and two histograms, one of them two-lobed.
std::vector<LabelledModel> mixed_models(std::mt19937_64& rng) {
  Eigen::Matrix3d correlated;
  correlated << 80, 40, -20, 40, 50, 5, -20, 5, 30;
  std::vector<cv::Vec3b> lobes = gaussian_pixels({70, 90, 200}, isotropic(5), 2000, rng);
  const auto second = gaussian_pixels({150, 100, 190}, isotropic(5), 2000, rng);
  lobes.insert(lobes.end(), second.begin(), second.end());
  return {{0, gaussian({100, 110, 130}, isotropic(8))},
          {1, gaussian({220, 128, 128}, correlated)},
          {2, fit_histogram(gaussian_pixels({150, 60, 180}, isotropic(7), 3000, rng), 32)},
          {3, gaussian({130, 100, 160}, isotropic(25))},
          {4, fit_histogram(lobes, 16)},
          {6, gaussian({40, 160, 90}, Eigen::Vector3d(4, 30, 9).asDiagonal())}};
}

std::vector<std::string> seven_names() { return {"green", "white", "orange", "pink", "yellow", "blue", "red"}; }

// The definition, evaluated model by model at one cell: the argmax label, or unknown outside every likely region.
struct OracleAnswer {
  Label label;
  bool ambiguous;  // a near-tie in the argmax or a margin at the threshold: rounding may decide either way
};
OracleAnswer oracle(const std::vector<LabelledModel>& models, const std::vector<double>& thresholds,
                    const Eigen::Vector3d& center) {
  double best = -INFINITY, second = -INFINITY, best_margin = -INFINITY;
  Label label = kUnknownLabel;
  for (std::size_t i = 0; i < models.size(); ++i) {
    const LabelledModel& m = models[i];
    const double v = log_density(m.model, center);
    best_margin = std::max(best_margin, v - thresholds[i]);
    if (v > best) {
      second = best;
      best = v;
      label = m.label;
    } else {
      second = std::max(second, v);
    }
  }
  const bool ambiguous = std::abs(best_margin) < 1e-9 || (std::isfinite(best) && best - second < 1e-9);
  return {best_margin >= 0 ? label : kUnknownLabel, ambiguous};
}

cv::Vec3b random_pixel(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> level(0, 255);
  return cv::Vec3b(static_cast<unsigned char>(level(rng)), static_cast<unsigned char>(level(rng)),
                   static_cast<unsigned char>(level(rng)));
}

TEST(ColorMap, CellCentersAreTheMiddleOfTheirLevels) {
  EXPECT_DOUBLE_EQ(cell_center_level(0, 8), 0);
  EXPECT_DOUBLE_EQ(cell_center_level(17, 8), 17);
  EXPECT_DOUBLE_EQ(cell_center_level(0, 7), 0.5);
  EXPECT_DOUBLE_EQ(cell_center_level(127, 7), 254.5);
  EXPECT_DOUBLE_EQ(cell_center_level(3, 5), 27.5);  // levels 24..31
}

TEST(ColorMap, FastBuilderMatchesBruteForceOracle) {
  std::mt19937_64 rng(21);
  const std::vector<LabelledModel> models = mixed_models(rng);
  std::vector<double> thresholds;
  for (const LabelledModel& m : models) thresholds.push_back(likely_log_density_threshold(m.model, 0.995));
  for (int bits : {5, 6, 7, 8}) {
    const ColorMap map = ColorMap::build(seven_names(), models, {bits, 0.995, 2});
    const int cells = 1 << bits;
    std::vector<int> seen(256, 0);
    int ambiguous = 0;
    std::uniform_int_distribution<int> cell(0, cells - 1);
    for (int i = 0; i < 20000; ++i) {
      const int y = cell(rng), cb = cell(rng), cr = cell(rng);
      const Eigen::Vector3d center(cell_center_level(y, bits), cell_center_level(cb, bits),
                                   cell_center_level(cr, bits));
      const OracleAnswer expected = oracle(models, thresholds, center);
      const Label got = map.table()[(static_cast<std::size_t>(y) * cells + cb) * cells + cr];
      if (expected.ambiguous) {
        ++ambiguous;
        continue;
      }
      ASSERT_EQ(got, expected.label) << bits << " bits, cell " << y << "," << cb << "," << cr;
      ++seen[got];
    }
    EXPECT_LT(ambiguous, 20);
    // The random cells reach the unknown region and, at the finer resolutions, every label's region.
    EXPECT_GT(seen[kUnknownLabel], 1000);
    if (bits >= 7) {
      for (const LabelledModel& m : models) EXPECT_GT(seen[m.label], 0) << "label " << int(m.label);
    }
  }
}

TEST(ColorMap, ModelCentersGetTheirLabelAndFarCellsAreUnknown) {
  std::mt19937_64 rng(22);
  const ColorMap map = ColorMap::build(seven_names(), mixed_models(rng), {});
  EXPECT_EQ(map.lookup({100, 110, 130}), 0);
  EXPECT_EQ(map.lookup({220, 128, 128}), 1);
  EXPECT_EQ(map.lookup({150, 60, 180}), 2);
  EXPECT_EQ(map.lookup({70, 90, 200}), 4);
  EXPECT_EQ(map.lookup({150, 100, 190}), 4);
  EXPECT_EQ(map.lookup({40, 160, 90}), 6);
  for (const cv::Vec3b& far : {cv::Vec3b(0, 0, 0), cv::Vec3b(0, 255, 0), cv::Vec3b(255, 0, 255),
                              cv::Vec3b(128, 255, 255), cv::Vec3b(255, 255, 0)})
    EXPECT_EQ(map.lookup(far), kUnknownLabel);
  // Between the two histogram lobes there are no samples: not yellow there.
  EXPECT_NE(map.lookup({110, 95, 195}), 4);
}

TEST(ColorMap, ThreadCountDoesNotChangeTheTable) {
  std::mt19937_64 rng(23);
  const std::vector<LabelledModel> models = mixed_models(rng);
  const ColorMap one = ColorMap::build(seven_names(), models, {7, 0.995, 1});
  for (int threads : {2, 3, 200}) {
    const ColorMap many = ColorMap::build(seven_names(), models, {7, 0.995, threads});
    EXPECT_TRUE(std::equal(one.table().begin(), one.table().end(), many.table().begin())) << threads;
  }
}

TEST(ColorMap, WithoutModelsEverythingIsUnknown) {
  const ColorMap map = ColorMap::build({"green"}, {}, {6, 0.995, 2});
  EXPECT_EQ(std::count(map.table().begin(), map.table().end(), kUnknownLabel), 1 << 18);
}

// The per-pixel definition of apply, written out independently of the map's own index code.
Label naive_lookup(const ColorMap& map, const cv::Vec3b& p) {
  const int b = map.bits_per_channel(), s = 8 - b;
  const std::size_t index = ((std::size_t(p[0]) >> s) << (2 * b)) + ((std::size_t(p[1]) >> s) << b) + (p[2] >> s);
  return map.table()[index];
}

TEST(ColorMap, ApplyMatchesNaivePerPixelLookup) {
  std::mt19937_64 rng(24);
  const std::vector<LabelledModel> models = mixed_models(rng);
  for (int bits : {5, 6, 7, 8}) {
    const ColorMap map = ColorMap::build(seven_names(), models, {bits, 0.995, 2});
    // Half the pixels from the models' neighbourhoods (labelled cells), half uniform (mostly unknown).
    YccImage frame(157, 211);
    const auto near = gaussian_pixels({130, 100, 160}, isotropic(30), frame.total(), rng);
    for (std::size_t i = 0; i < frame.total(); ++i)
      frame(static_cast<int>(i / 211), static_cast<int>(i % 211)) = i % 2 ? near[i] : random_pixel(rng);
    const LabelImage labels = map.apply(frame);
    int labelled = 0;
    for (int r = 0; r < frame.rows; ++r)
      for (int c = 0; c < frame.cols; ++c) {
        ASSERT_EQ(labels(r, c), naive_lookup(map, frame(r, c))) << bits << " bits at " << r << "," << c;
        labelled += labels(r, c) != kUnknownLabel;
      }
    EXPECT_GT(labelled, 1000);
    // A region of interest: rows that are not contiguous in memory, written into a view of a bigger image.
    const cv::Rect roi(3, 5, 100, 70);
    LabelImage canvas(frame.size(), Label{77});
    LabelImage view = canvas(roi);
    map.apply(frame(roi), view);
    for (int r = 0; r < frame.rows; ++r)
      for (int c = 0; c < frame.cols; ++c)
        ASSERT_EQ(canvas(r, c), roi.contains({c, r}) ? labels(r, c) : Label{77}) << r << "," << c;
  }
}

TEST(ColorMap, ApplyWritesIntoThePreallocatedImage) {
  std::mt19937_64 rng(25);
  const ColorMap map = ColorMap::build(seven_names(), mixed_models(rng), {});
  const YccImage frame(160, 208, cv::Vec3b(100, 110, 130));
  LabelImage out(160, 208, Label{9});
  const uchar* before = out.data;
  map.apply(frame, out);
  EXPECT_EQ(out.data, before);
  EXPECT_EQ(cv::countNonZero(out), 0);  // all green (label 0)
  LabelImage wrong(100, 208);
  EXPECT_THROW(map.apply(frame, wrong), std::invalid_argument);
}

TEST(ColorMap, RejectsInconsistentInput) {
  const GaussianModel g = gaussian({1, 2, 3}, isotropic(3));
  EXPECT_THROW(ColorMap::build({"a"}, {{1, g}}, {}), std::invalid_argument);        // label beyond names
  EXPECT_THROW(ColorMap::build({"a", "b"}, {{0, g}, {0, g}}, {}), std::invalid_argument);  // two models
  EXPECT_THROW(ColorMap::build({"a"}, {{0, g}}, {4, 0.995, 1}), std::invalid_argument);
  EXPECT_THROW(ColorMap::build({"a"}, {{0, g}}, {7, 1.0, 1}), std::invalid_argument);
  EXPECT_THROW(ColorMap::build({"a"}, {{0, g}}, {7, 0.9, 0}), std::invalid_argument);
  EXPECT_THROW(ColorMap::build({"a"}, {{0, gaussian({1, 2, 3}, -isotropic(3))}}, {}), std::invalid_argument);
  EXPECT_THROW(ColorMap(5, 0.995, {"a"}, {}, std::vector<Label>(100)), std::invalid_argument);
  std::vector<Label> table(1 << 15, kUnknownLabel);
  table[5] = 1;  // beyond the one name
  try {
    ColorMap(5, 0.995, {"a"}, {}, table);
    FAIL() << "accepted a table label beyond the names";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("label 1 beyond the 1 label names"));
  }
}

}  // namespace
}  // namespace autocolor::color
