// The illumination stage: a frame's (r, g) histogram, JS distances, and Algorithm 1's 0.5 s test,
// each beside a straightforward baseline. Frames are the synthetic field frames of the tests
// (≈550 non-zero bins; real ERS-7 frames have 530–850, docs/performance-illumination.md).
#include <benchmark/benchmark.h>

#include <random>

#include "core/illumination/illumination_decision.hpp"
#include "core/illumination/js_distance.hpp"
#include "tests/illumination/oracles.hpp"
#include "tests/illumination/synthetic.hpp"

namespace {

using namespace autocolor::illumination;

// Frames of one light that differ in noise and in how much of each surface they see.
autocolor::color::YccImage frame_number(int i) {
  std::mt19937_64 rng(1000 + i);
  return testing::field_frame(rng, 3.0 + 0.2 * (i % 10));
}

RgPdf frame_pdf(int i) { return rg_histogram(frame_number(i)).pdf(); }

// A pdf with every one of the 4096 bins occupied (the worst case for the sparse distance).
RgPdf dense_pdf(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> weight(0.1, 1.0);
  std::vector<double> weights(kRgBinCount);
  for (double& w : weights) w = weight(rng);
  return RgPdf::from_weights(weights);
}

void BM_RgHistogram(benchmark::State& state) {
  const auto frame = frame_number(0);
  for (auto _ : state) benchmark::DoNotOptimize(rg_histogram(frame));
  state.SetItemsProcessed(state.iterations() * frame.total());
}
BENCHMARK(BM_RgHistogram)->Unit(benchmark::kMicrosecond);

void BM_RgHistogramBaselinePerPixelDouble(benchmark::State& state) {
  const auto frame = frame_number(0);
  for (auto _ : state) benchmark::DoNotOptimize(testing::reference_rg_histogram(frame));
  state.SetItemsProcessed(state.iterations() * frame.total());
}
BENCHMARK(BM_RgHistogramBaselinePerPixelDouble)->Unit(benchmark::kMicrosecond);

void BM_JsDistanceSparseFrames(benchmark::State& state) {
  const RgPdf a = frame_pdf(1), b = frame_pdf(2);
  state.counters["bins_a"] = double(a.bins().size());
  state.counters["bins_b"] = double(b.bins().size());
  for (auto _ : state) benchmark::DoNotOptimize(js_distance(a, b));
}
BENCHMARK(BM_JsDistanceSparseFrames)->Unit(benchmark::kMicrosecond);

// Noisier frames, as many occupied bins as the busiest real ERS-7 frame (≈850).
RgPdf busy_frame_pdf(int i) {
  std::mt19937_64 rng(2000 + i);
  return rg_histogram(testing::field_frame(rng, 5.5)).pdf();
}

void BM_JsDistanceSparseBusyFrames(benchmark::State& state) {
  const RgPdf a = busy_frame_pdf(1), b = busy_frame_pdf(2);
  state.counters["bins_a"] = double(a.bins().size());
  state.counters["bins_b"] = double(b.bins().size());
  for (auto _ : state) benchmark::DoNotOptimize(js_distance(a, b));
}
BENCHMARK(BM_JsDistanceSparseBusyFrames)->Unit(benchmark::kMicrosecond);

void BM_JsDistanceBaselineDenseLoopFrames(benchmark::State& state) {
  const std::vector<double> a = frame_pdf(1).dense(), b = frame_pdf(2).dense();
  for (auto _ : state) benchmark::DoNotOptimize(testing::dense_js_distance(a, b));
}
BENCHMARK(BM_JsDistanceBaselineDenseLoopFrames)->Unit(benchmark::kMicrosecond);

void BM_JsDistanceSparseAllBinsOccupied(benchmark::State& state) {
  const RgPdf a = dense_pdf(1), b = dense_pdf(2);
  for (auto _ : state) benchmark::DoNotOptimize(js_distance(a, b));
}
BENCHMARK(BM_JsDistanceSparseAllBinsOccupied)->Unit(benchmark::kMicrosecond);

void BM_JsDistanceBaselineDenseLoopAllBinsOccupied(benchmark::State& state) {
  const std::vector<double> a = dense_pdf(1).dense(), b = dense_pdf(2).dense();
  for (auto _ : state) benchmark::DoNotOptimize(testing::dense_js_distance(a, b));
}
BENCHMARK(BM_JsDistanceBaselineDenseLoopAllBinsOccupied)->Unit(benchmark::kMicrosecond);

// Algorithm 1 lines 12–30 every 0.5 s: the frame's histogram, then dAvg against 10 illuminations of 50
// histograms each and the decision. The illuminations are frames of one light re-seeded, so every
// distance is a real frame-to-frame one.
struct TenIlluminations {
  std::vector<IlluminationModel> known;
  std::vector<std::vector<std::vector<double>>> dense_sets;  // the same, dense, for the baseline
  autocolor::color::YccImage frame = frame_number(999);

  TenIlluminations() {
    for (int light = 0; light < 10; ++light) {
      std::vector<RgPdf> set;
      std::vector<std::vector<double>> dense_set;
      for (int i = 0; i < 50; ++i) {
        set.push_back(frame_pdf(light * 50 + i));
        dense_set.push_back(set.back().dense());
      }
      known.emplace_back(std::move(set));
      dense_sets.push_back(std::move(dense_set));
    }
  }
};

const TenIlluminations& ten_illuminations() {
  static const TenIlluminations instance;
  return instance;
}

void BM_IlluminationTest10x50(benchmark::State& state) {
  const TenIlluminations& setup = ten_illuminations();
  for (auto _ : state) {
    const RgPdf test = rg_histogram(setup.frame).pdf();
    benchmark::DoNotOptimize(decide_illumination(setup.known, 0, &setup.known[1], test));
  }
}
BENCHMARK(BM_IlluminationTest10x50)->Unit(benchmark::kMicrosecond);

void BM_IlluminationTest10x50BaselineDense(benchmark::State& state) {
  const TenIlluminations& setup = ten_illuminations();
  for (auto _ : state) {
    const std::vector<double> test = testing::reference_rg_histogram(setup.frame).pdf().dense();
    double sum = 0;
    for (const auto& set : setup.dense_sets)
      for (const auto& member : set) sum += testing::dense_js_distance(test, member);
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_IlluminationTest10x50BaselineDense)->Unit(benchmark::kMicrosecond);

// Revising Ê with one frame (Algorithm 1 line 9) beside rebuilding the model from its 50 histograms.
void BM_IlluminationModelAdd(benchmark::State& state) {
  IlluminationModel model = ten_illuminations().known[0];
  const RgPdf frame = frame_pdf(777);
  for (auto _ : state) model.add(frame);
}
BENCHMARK(BM_IlluminationModelAdd)->Unit(benchmark::kMicrosecond);

void BM_IlluminationModelBaselineRebuild(benchmark::State& state) {
  const auto members = ten_illuminations().known[0].histograms();
  const std::vector<RgPdf> set(members.begin(), members.end());
  for (auto _ : state) benchmark::DoNotOptimize(IlluminationModel(set));
}
BENCHMARK(BM_IlluminationModelBaselineRebuild)->Unit(benchmark::kMicrosecond);

}  // namespace
