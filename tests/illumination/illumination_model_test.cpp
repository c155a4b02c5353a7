#include "core/illumination/illumination_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/illumination/js_distance.hpp"
#include "tests/illumination/synthetic.hpp"

namespace autocolor::illumination {
namespace {

using testing::SyntheticIllumination;

std::vector<RgPdf> sample_set(const SyntheticIllumination& light, std::mt19937_64& rng, int count, int pixels) {
  std::vector<RgPdf> set;
  for (int i = 0; i < count; ++i) set.push_back(light.sample(rng, pixels).pdf());
  return set;
}

DistanceGaussian gaussian_of(const std::vector<double>& xs) {
  double mean = 0, ss = 0;
  for (double x : xs) mean += x;
  mean /= double(xs.size());
  for (double x : xs) ss += (x - mean) * (x - mean);
  return {mean, std::sqrt(ss / double(xs.size() - 1))};
}

// Brute force: every pair, and each member's mean distance to the others.
void expect_statistics_of(const IlluminationModel& model, const std::vector<RgPdf>& set) {
  std::vector<double> pairs, averages;
  for (std::size_t i = 0; i < set.size(); ++i) {
    double row = 0;
    for (std::size_t j = 0; j < set.size(); ++j) {
      if (i == j) continue;
      row += js_distance(set[i], set[j]);
      if (j > i) pairs.push_back(js_distance(set[i], set[j]));
    }
    averages.push_back(row / double(set.size() - 1));
  }
  const DistanceGaussian pair = gaussian_of(pairs), average = gaussian_of(averages);
  // The bound: the k-th smallest average, k = min(n, ceil(0.95 (n + 1))).
  std::sort(averages.begin(), averages.end());
  const std::size_t k = std::min(set.size(), static_cast<std::size_t>(std::ceil(0.95 * double(set.size() + 1) - 1e-9)));
  EXPECT_NEAR(model.pairwise_distances().mean, pair.mean, 1e-12);
  EXPECT_NEAR(model.pairwise_distances().sd, pair.sd, 1e-9);
  EXPECT_NEAR(model.average_distances().mean, average.mean, 1e-12);
  EXPECT_NEAR(model.average_distances().sd, average.sd, 1e-9);
  EXPECT_EQ(model.upper_bound(), averages[k - 1]);
}

TEST(IlluminationModel, StatisticsMatchBruteForce) {
  std::mt19937_64 rng(1);
  const auto set = sample_set(testing::field_illumination(), rng, 12, 3000);
  const IlluminationModel model(set);
  expect_statistics_of(model, set);
  // The mean of the leave-one-out averages is the mean pairwise distance; their spread is smaller.
  EXPECT_NEAR(model.average_distances().mean, model.pairwise_distances().mean, 1e-12);
  EXPECT_LT(model.average_distances().sd, model.pairwise_distances().sd);
}

TEST(IlluminationModel, AddingBeyondCapacityKeepsTheMostRecentAndEqualsARebuild) {
  std::mt19937_64 rng(2);
  const auto stream = sample_set(testing::field_illumination(), rng, 17, 2000);
  IlluminationModel model({stream.begin(), stream.begin() + 4}, 6);
  for (std::size_t i = 4; i < stream.size(); ++i) model.add(stream[i]);
  EXPECT_EQ(model.histograms().size(), 6u);
  const std::vector<RgPdf> last_six(stream.end() - 6, stream.end());
  expect_statistics_of(model, last_six);
  const RgPdf probe = testing::field_illumination().sample(rng, 2000).pdf();
  EXPECT_NEAR(model.average_distance(probe), IlluminationModel(last_six).average_distance(probe), 1e-15);
}

TEST(IlluminationModel, RejectsTooFewEmptyOrTooManyHistograms) {
  std::mt19937_64 rng(3);
  const auto set = sample_set(testing::field_illumination(), rng, 4, 500);
  EXPECT_THROW(IlluminationModel({set[0], set[1]}), std::invalid_argument);
  EXPECT_THROW(IlluminationModel({set[0], set[1], RgPdf()}), std::invalid_argument);
  EXPECT_THROW(IlluminationModel(set, 3), std::invalid_argument);
  IlluminationModel model(set);
  EXPECT_THROW(model.add(RgPdf()), std::invalid_argument);
}

TEST(IlluminationModel, BoundIsTheKthSmallestLeaveOneOutAverage) {
  // n = 12: k = ceil(0.95 · 13) = 13 > n, so the largest; n = 39: k = 38; n = 50: k = ceil(48.45) = 49.
  std::mt19937_64 rng(4);
  for (int n : {3, 12, 39, 50}) {
    const auto set = sample_set(testing::field_illumination(), rng, n, 400);
    expect_statistics_of(IlluminationModel(set), set);
  }
}

// Calibration over independent trials, each with a fresh set of kSetSize frames and a fresh test frame.
// With n = 39 the bound is the 38th of 39 leave-one-out averages, so a frame of the same process is within
// range with probability 38/40 = 0.95 exactly (exchangeability; no distributional assumption). The
// binomial sd over kTrials = 600 is sqrt(0.95 · 0.05 / 600) = 0.0089; we accept 3.5 sd (±0.031).
constexpr int kTrials = 600;
constexpr int kSetSize = 39;
constexpr int kPixels = 600;

struct Coverage {
  double ours = 0;      // dAvg vs the leave-one-out bound
  double pairwise = 0;  // the literal reading: dAvg vs mean + 1.645 sd of the pairwise distances
};

Coverage coverage(const SyntheticIllumination& learned, const SyntheticIllumination& tested, int trials,
                  std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  int within = 0, within_pairwise = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const IlluminationModel model(sample_set(learned, rng, kSetSize, kPixels));
    const double d_avg = model.average_distance(tested.sample(rng, kPixels).pdf());
    within += model.within_range(d_avg);
    within_pairwise += d_avg <= model.pairwise_distances().mean + 1.6448536269514722 * model.pairwise_distances().sd;
  }
  return {double(within) / trials, double(within_pairwise) / trials};
}

TEST(IlluminationModel, SameProcessIsWithinRangeNinetyFivePercentOfTheTime) {
  const Coverage c = coverage(testing::field_illumination(), testing::field_illumination(), kTrials, 42);
  EXPECT_NEAR(c.ours, 0.95, 3.5 * std::sqrt(0.95 * 0.05 / kTrials));
  // The pairwise Gaussian is wider than dAvg's spread (an average over the set varies less than one
  // distance), so the literal reading accepts clearly more than 95% (docs/illumination.md).
  EXPECT_GT(c.pairwise, 0.95 + 3.5 * std::sqrt(0.95 * 0.05 / kTrials));
  RecordProperty("coverage", std::to_string(c.ours));
  RecordProperty("coverage_pairwise_rule", std::to_string(c.pairwise));
}

TEST(IlluminationModel, ShiftedProcessIsOutOfRange) {
  // Every surface's chromaticity moved by 1.5 bins in r and −1 in g (a colour-temperature change).
  const SyntheticIllumination light = testing::field_illumination();
  constexpr int kShiftTrials = 200;
  EXPECT_LE(coverage(light, light.shifted(1.5, -1.0), kShiftTrials, 43).ours, 0.01);
}

}  // namespace
}  // namespace autocolor::illumination
