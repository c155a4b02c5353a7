#include "core/color/training.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/color/evaluation.hpp"
#include "tests/support/color_samples.hpp"

namespace autocolor::color {
namespace {

double standard_normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Three colors whose means step by `step` along Y, isotropic sigma: frames of random labels drawn from them.
std::vector<LabelledFrame> three_color_frames(double step, double sigma, int frames, std::mt19937_64& rng) {
  std::vector<LabelledFrame> result;
  std::uniform_int_distribution<int> pick(0, 3);  // 3 = unlabelled
  std::normal_distribution<double> noise(0, sigma);
  for (int f = 0; f < frames; ++f) {
    LabelledFrame frame{YccImage(48, 64), LabelImage(48, 64)};
    for (int r = 0; r < 48; ++r)
      for (int c = 0; c < 64; ++c) {
        const int l = pick(rng);
        frame.labels(r, c) = l == 3 ? kUnknownLabel : static_cast<Label>(l);
        const Eigen::Vector3d mean(100 + step * (l == 3 ? 5 : l), 120, 140);
        frame.image(r, c) = testing::to_pixel(mean + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
      }
    result.push_back(std::move(frame));
  }
  return result;
}

TEST(Training, AccuracyReachesTheBayesBound) {
  std::mt19937_64 rng(41);
  const double step = 20, sigma = 5;
  const auto train = three_color_frames(step, sigma, 4, rng);
  const auto test = three_color_frames(step, sigma, 4, rng);
  TrainingOptions options;
  options.samples_per_label = 2000;
  const TrainingResult result = train_color_map(train, {"green", "white", "orange"}, options, rng);
  ASSERT_EQ(result.labels.size(), 3u);
  for (const LabelTrainingReport& r : result.labels) {
    EXPECT_GT(r.labelled_pixels, 2700u);  // 4 frames * 3072 pixels / 4
    EXPECT_EQ(r.samples, 2000u);
    ASSERT_TRUE(r.choice);
    EXPECT_TRUE(std::holds_alternative<GaussianModel>(r.choice->model));
  }
  // Bayes accuracy with equal priors: the outer colors err on one side, the middle one on both.
  const double bayes = 1 - 4.0 / 3.0 * standard_normal_cdf(-step / (2 * sigma));
  const SegmentationScore score = evaluate_segmentation(result.map, test, result.map.label_names());
  EXPECT_GT(score.pixels, 9000u);
  // Up to 0.5% of each color's pixels fall outside its 99.5% region (unknown); estimation and quantisation
  // cost well under 1%; the sampling error of the accuracy is ~0.2%.
  EXPECT_GT(score.accuracy(), bayes - 0.005 - 0.01);
  EXPECT_LT(score.accuracy(), bayes + 0.006);
}

TEST(Training, RejectsLabelsBeyondTheNames) {
  std::mt19937_64 rng(42);
  std::vector<LabelledFrame> frames = three_color_frames(20, 5, 1, rng);
  frames[0].labels(3, 4) = 7;
  EXPECT_THROW(train_color_map(frames, {"a", "b", "c"}, {}, rng), std::invalid_argument);
  frames[0].labels = LabelImage(10, 10, Label{0});
  EXPECT_THROW(train_color_map(frames, {"a", "b", "c"}, {}, rng), std::invalid_argument);
}

TEST(Training, LabelWithoutPixelsGetsNoModel) {
  std::mt19937_64 rng(43);
  const auto frames = three_color_frames(20, 5, 1, rng);
  const TrainingResult result = train_color_map(frames, {"a", "b", "c", "never"}, {}, rng);
  EXPECT_FALSE(result.labels[3].choice);
  EXPECT_EQ(result.map.models().size(), 3u);
  EXPECT_EQ(std::count(result.map.table().begin(), result.map.table().end(), Label{3}), 0);
}

TEST(Evaluation, CountsMatchByNameAndUnknownIsWrong) {
  // A 5-bit map: cells of pixel level 0 are "yellow" (map label 0), level 255 "green" (1), the rest unknown.
  std::vector<Label> table(1 << 15, kUnknownLabel);
  table.front() = 0;
  table.back() = 1;
  const ColorMap map(5, 0.995, {"yellow", "green"}, {}, table);
  const cv::Vec3b yellow_px(0, 0, 0), green_px(255, 255, 255), other_px(100, 100, 100);
  // Truth names in another order, with a label the map lacks.
  const std::vector<std::string> truth_names = {"green", "blue", "yellow"};
  LabelledFrame frame{YccImage(1, 6), LabelImage(1, 6)};
  const cv::Vec3b pixels[] = {green_px, green_px, yellow_px, other_px, yellow_px, green_px};
  const Label truth[] = {0, 0, 2, 2, 1, kUnknownLabel};
  for (int c = 0; c < 6; ++c) frame.image(0, c) = pixels[c], frame.labels(0, c) = truth[c];
  const SegmentationScore score = evaluate_segmentation(map, std::vector<LabelledFrame>{frame}, truth_names);
  EXPECT_EQ(score.pixels, 5u);
  EXPECT_EQ(score.correct, 3u);  // two greens, one yellow
  EXPECT_DOUBLE_EQ(score.accuracy(), 0.6);
  const LabelScore& green = score.per_label[0];
  EXPECT_EQ(green.support, 2u);
  EXPECT_DOUBLE_EQ(green.precision(), 1.0);
  EXPECT_DOUBLE_EQ(green.recall(), 1.0);
  const LabelScore& blue = score.per_label[1];  // its one pixel was called yellow
  EXPECT_EQ(blue.support, 1u);
  EXPECT_DOUBLE_EQ(blue.recall(), 0.0);
  EXPECT_TRUE(std::isnan(blue.precision()));
  const LabelScore& yellow = score.per_label[2];  // one right, one unknown; one blue pixel called yellow
  EXPECT_EQ(yellow.support, 2u);
  EXPECT_DOUBLE_EQ(yellow.recall(), 0.5);
  EXPECT_DOUBLE_EQ(yellow.precision(), 0.5);
}

}  // namespace
}  // namespace autocolor::color
