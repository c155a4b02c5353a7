#include "core/illumination/js_distance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tests/illumination/oracles.hpp"

namespace autocolor::illumination {
namespace {

constexpr double kLn2 = std::numbers::ln2;

// A pdf from masses on the first bins.
RgPdf pdf_of(std::initializer_list<double> masses) {
  std::vector<double> weights(kRgBinCount, 0.0);
  std::copy(masses.begin(), masses.end(), weights.begin());
  return RgPdf::from_weights(weights);
}

TEST(JsDistance, HandComputedCases) {
  // a = (1, 0), b = (½, ½): m = (¾, ¼); KL(a, m) = ln(4/3), KL(b, m) = ½ ln(⅔) + ½ ln 2 = ½ ln(4/3),
  // so JS = ¾ ln(4/3) = 0.2157615543388357.
  EXPECT_NEAR(js_distance(pdf_of({1, 0}), pdf_of({0.5, 0.5})), 0.75 * std::log(4.0 / 3.0), 1e-15);
  EXPECT_NEAR(0.75 * std::log(4.0 / 3.0), 0.2157615543388357, 1e-15);
  // a = (½, ½, 0), b = (0, ½, ½): m = (¼, ½, ¼); each KL = ½ ln 2, JS = ½ ln 2.
  EXPECT_NEAR(js_distance(pdf_of({0.5, 0.5, 0}), pdf_of({0, 0.5, 0.5})), 0.5 * kLn2, 1e-15);
  // a = (0.9, 0.1), b = (0.1, 0.9): m = (½, ½); each KL = 0.9 ln 1.8 + 0.1 ln 0.2.
  EXPECT_NEAR(js_distance(pdf_of({0.9, 0.1}), pdf_of({0.1, 0.9})), 0.9 * std::log(1.8) + 0.1 * std::log(0.2), 1e-15);
}

TEST(JsDistance, DisjointSupportsAreExactlyLn2) {
  EXPECT_EQ(js_distance(pdf_of({1, 0}), pdf_of({0, 1})), kLn2);
  EXPECT_EQ(js_distance(pdf_of({0.3, 0.7, 0, 0}), pdf_of({0, 0, 0.5, 0.5})), kLn2);
}

TEST(JsDistance, EqualInputsAreZeroAndScaleDoesNotMatter) {
  EXPECT_EQ(js_distance(pdf_of({0.2, 0.3, 0.5}), pdf_of({2, 3, 5})), 0.0);
}

TEST(JsDistance, EmptyPdfIsFarthestFromAnyOther) {
  EXPECT_EQ(js_distance(RgPdf(), pdf_of({1})), kLn2);
  EXPECT_EQ(js_distance(pdf_of({1}), RgPdf()), kLn2);
  EXPECT_EQ(js_distance(RgPdf(), RgPdf()), 0.0);
}

// Random pdfs of varied sparsity: some bins zero in one, the other or both.
RgPdf random_pdf(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double occupancy = std::pow(10.0, -3.0 * unit(rng));  // 0.1% to 100% of the bins
  const int window = 1 + static_cast<int>(unit(rng) * kRgBinCount);  // supports often overlap only partly
  const int offset = static_cast<int>(unit(rng) * (kRgBinCount - window));
  std::vector<double> weights(kRgBinCount, 0.0);
  for (int i = offset; i < offset + window; ++i)
    if (unit(rng) < occupancy) weights[i] = -std::log(unit(rng) + 1e-300);
  weights[offset] += 1.0;  // never empty
  return RgPdf::from_weights(weights);
}

TEST(JsDistance, RandomPairsAgreeWithEq3TermByTermAndAreSymmetricAndBounded) {
  std::mt19937_64 rng(2024);
  for (int trial = 0; trial < 1000; ++trial) {
    const RgPdf a = random_pdf(rng), b = random_pdf(rng);
    const double ab = js_distance(a, b), ba = js_distance(b, a);
    EXPECT_NEAR(ab, testing::dense_js_distance(a.dense(), b.dense()), 1e-12) << trial;
    EXPECT_NEAR(ab, ba, 1e-14) << trial;
    EXPECT_GE(ab, 0.0);
    EXPECT_LE(ab, kLn2);
    EXPECT_NEAR(js_distance(a, a), 0.0, 1e-14);
  }
}

TEST(JsDistance, AverageIsTheMeanOfTheDistances) {
  std::mt19937_64 rng(5);
  const RgPdf test = random_pdf(rng);
  std::vector<RgPdf> set;
  double sum = 0;
  for (int i = 0; i < 20; ++i) {
    set.push_back(random_pdf(rng));
    sum += js_distance(test, set.back());
  }
  EXPECT_NEAR(average_js_distance(test, set), sum / 20, 1e-15);
}

}  // namespace
}  // namespace autocolor::illumination
