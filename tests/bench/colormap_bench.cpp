// Color map: the per-frame apply (THE hot path) beside a plain table-lookup loop, and the table build beside a
// per-cell evaluation. Targets (docs/performance-color.md): apply <= 1.5 ns/pixel and <= 1.2x the plain loop;
// a 128^3 build from 7 Gaussians <= 10 ms on 2 threads, from 7 histograms <= 15 ms.
#include <benchmark/benchmark.h>

#include <random>

#include <Eigen/LU>

#include "core/color/color_map.hpp"
#include "tests/support/color_samples.hpp"

namespace {

using namespace autocolor::color;
using autocolor::testing::gaussian_pixels;

// Seven field colors as a calibrated camera might see them (YCbCr means, per-channel spreads).
struct ColorCluster {
  Eigen::Vector3d mean;
  Eigen::Vector3d sigma;
};
const ColorCluster kClusters[] = {
    {{90, 110, 110}, {12, 4, 4}},   {{220, 128, 128}, {15, 3, 3}}, {{140, 70, 200}, {10, 6, 6}},
    {{150, 130, 190}, {10, 5, 6}},  {{180, 50, 150}, {12, 5, 5}},  {{80, 170, 100}, {10, 6, 5}},
    {{70, 110, 180}, {8, 5, 6}},
};
const std::vector<std::string> kNames = {"green", "white", "orange", "pink", "yellow", "blue", "red"};

std::vector<std::vector<cv::Vec3b>> cluster_samples(std::size_t count) {
  std::mt19937_64 rng(1);
  std::vector<std::vector<cv::Vec3b>> samples;
  for (const ColorCluster& c : kClusters)
    samples.push_back(gaussian_pixels(c.mean, c.sigma.array().square().matrix().asDiagonal(), count, rng));
  return samples;
}

std::vector<LabelledModel> gaussian_models() {
  std::vector<LabelledModel> models;
  for (const auto& s : cluster_samples(3000)) models.push_back({static_cast<Label>(models.size()), fit_gaussian(s)});
  return models;
}

std::vector<LabelledModel> histogram_models() {
  std::vector<LabelledModel> models;
  for (const auto& s : cluster_samples(3000))
    models.push_back({static_cast<Label>(models.size()), fit_histogram(s, 32)});
  return models;
}

// A 208 x 160 frame: horizontal bands of the seven colors (carpet the widest) plus 10% unlabelled clutter.
YccImage field_frame() {
  std::mt19937_64 rng(2);
  const auto samples = cluster_samples(208 * 160);
  std::uniform_int_distribution<int> level(0, 255);
  YccImage frame(160, 208);
  for (int r = 0; r < frame.rows; ++r)
    for (int c = 0; c < frame.cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * frame.cols + c;
      if (i % 10 == 0) {
        frame(r, c) = cv::Vec3b(static_cast<uchar>(level(rng)), static_cast<uchar>(level(rng)),
                                static_cast<uchar>(level(rng)));
        continue;
      }
      const int band = r < 80 ? 0 : 1 + (r - 80) * 6 / 80;
      frame(r, c) = samples[static_cast<std::size_t>(band)][i];
    }
  return frame;
}

// Worst case for the cache: every pixel uniform over the cube, so lookups spread over the whole 2 MiB table.
YccImage uniform_frame() {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> level(0, 255);
  YccImage frame(160, 208);
  for (cv::Vec3b& p : frame)
    p = cv::Vec3b(static_cast<uchar>(level(rng)), static_cast<uchar>(level(rng)), static_cast<uchar>(level(rng)));
  return frame;
}

// Argument 0: the field frame; 1: the uniform frame.
YccImage frame_for(const benchmark::State& state) { return state.range(0) == 0 ? field_frame() : uniform_frame(); }

// Baseline: the plain per-pixel index computation and lookup over the same frame and table.
void BM_ApplyPlainLookup(benchmark::State& state) {
  const ColorMap map = ColorMap::build(kNames, gaussian_models(), {7, 0.995, 2});
  const YccImage frame = frame_for(state);
  LabelImage out(frame.size());
  const Label* table = map.table().data();
  for (auto _ : state) {
    const cv::Vec3b* in = frame.ptr<cv::Vec3b>(0);
    Label* o = out.ptr<Label>(0);
    for (std::size_t i = 0; i < frame.total(); ++i)
      o[i] = table[(in[i][0] >> 1) << 14 | (in[i][1] >> 1) << 7 | (in[i][2] >> 1)];
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * frame.total()));
}
BENCHMARK(BM_ApplyPlainLookup)->ArgName("uniform")->Arg(0)->Arg(1);

void BM_ColorMapApply(benchmark::State& state) {
  const ColorMap map = ColorMap::build(kNames, gaussian_models(), {7, 0.995, 2});
  const YccImage frame = frame_for(state);
  LabelImage out(frame.size());
  for (auto _ : state) {
    map.apply(frame, out);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * frame.total()));
}
BENCHMARK(BM_ColorMapApply)->ArgName("uniform")->Arg(0)->Arg(1);

// Baseline: every cell evaluated on its own (precomputed precision matrices, no row decomposition), one thread.
void BM_BuildPerCellGaussians(benchmark::State& state) {
  const std::vector<LabelledModel> models = gaussian_models();
  struct Prepared {
    Eigen::Vector3d mean;
    Eigen::Matrix3d precision;
    double log_peak, threshold;
  };
  std::vector<Prepared> prepared;
  for (const LabelledModel& m : models) {
    const auto& g = std::get<GaussianModel>(m.model);
    prepared.push_back({g.mean, g.covariance.inverse(), log_peak_density(g), likely_log_density_threshold(m.model, 0.995)});
  }
  std::vector<Label> table(1 << 21);
  for (auto _ : state) {
    for (int y = 0; y < 128; ++y)
      for (int cb = 0; cb < 128; ++cb)
        for (int cr = 0; cr < 128; ++cr) {
          const Eigen::Vector3d x(cell_center_level(y, 7), cell_center_level(cb, 7), cell_center_level(cr, 7));
          double best = -INFINITY;
          Label label = kUnknownLabel;
          bool likely = false;
          for (std::size_t m = 0; m < prepared.size(); ++m) {
            const Eigen::Vector3d d = x - prepared[m].mean;
            const double v = prepared[m].log_peak - 0.5 * d.dot(prepared[m].precision * d);
            likely |= v >= prepared[m].threshold;
            if (v > best) best = v, label = static_cast<Label>(m);
          }
          table[(static_cast<std::size_t>(y) << 14) | (cb << 7) | cr] = likely ? label : kUnknownLabel;
        }
    benchmark::DoNotOptimize(table.data());
  }
}
BENCHMARK(BM_BuildPerCellGaussians)->Unit(benchmark::kMillisecond);

void BM_ColorMapBuildGaussians(benchmark::State& state) {
  const std::vector<LabelledModel> models = gaussian_models();
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(ColorMap::build(kNames, models, {7, 0.995, threads}));
}
BENCHMARK(BM_ColorMapBuildGaussians)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ColorMapBuildHistograms(benchmark::State& state) {
  const std::vector<LabelledModel> models = histogram_models();
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(ColorMap::build(kNames, models, {7, 0.995, threads}));
}
BENCHMARK(BM_ColorMapBuildHistograms)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
