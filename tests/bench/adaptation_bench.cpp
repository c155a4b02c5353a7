// Algorithm 1's minor update in the agent: merge a color's new pixels (eq. 5), rebuild the 128³ map, revise Ê.
// The 0.5 s major test (10 illuminations × 50 histograms) is BM_IlluminationTest10x50 in illumination_bench.cpp;
// the adapter runs exactly that code (decide_illumination over IlluminationModel::test), so it is not repeated.
#include <benchmark/benchmark.h>

#include <random>

#include <opencv2/core.hpp>

#include "core/agent/illumination_adapter.hpp"
#include "core/color/color_map.hpp"
#include "core/illumination/rg_histogram.hpp"

namespace {

using namespace autocolor;

color::GaussianModel gaussian(const Eigen::Vector3d& mean, double sd) {
  color::GaussianModel model;
  model.mean = mean;
  model.covariance = Eigen::Matrix3d::Identity() * sd * sd;
  model.sample_count = 4000;
  return model;
}

// Seven field colors as Gaussians (the usual learned map), 7 bits per channel.
color::ColorMap seven_color_map() {
  const std::vector<Eigen::Vector3d> means = {{90, 110, 100}, {220, 128, 128}, {150, 70, 200}, {150, 130, 190},
                                              {190, 40, 150}, {70, 190, 100}, {80, 110, 210}};
  std::vector<color::LabelledModel> models;
  for (std::size_t i = 0; i < means.size(); ++i)
    models.push_back({static_cast<color::Label>(i), gaussian(means[i], 8)});
  std::vector<std::string> names(color::kFieldColorNames.begin(), color::kFieldColorNames.end());
  return color::ColorMap::build(std::move(names), std::move(models), {});
}

// A 208 × 160 frame of uniform noise over mid levels (cv::randu's own fixed seed).
color::YccImage noise_frame(int low = 40) {
  color::YccImage frame(160, 208);
  cv::randu(frame, cv::Scalar::all(low), cv::Scalar::all(220));
  return frame;
}

void BM_MinorUpdateWithMapRebuild(benchmark::State& state) {
  std::mt19937_64 rng(1);
  const color::YccImage frame = noise_frame();
  std::vector<illumination::RgPdf> pdfs;
  for (int i = 0; i < 50; ++i) pdfs.push_back(illumination::rg_histogram(noise_frame(40 + i % 5)).pdf());
  agent::IlluminationAdapter adapter({{"bench", seven_color_map(), illumination::IlluminationModel(pdfs)}}, 0);
  std::normal_distribution<double> noise(0, 6);
  std::vector<cv::Vec3b> samples;
  for (int i = 0; i < 3000; ++i)
    samples.emplace_back(static_cast<unsigned char>(140 + noise(rng)), static_cast<unsigned char>(130 + noise(rng)),
                         static_cast<unsigned char>(185 + noise(rng)));
  double time_s = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(adapter.minor_update(color::FieldColor::Pink, samples, frame, time_s += 1));
  }
}
BENCHMARK(BM_MinorUpdateWithMapRebuild)->Unit(benchmark::kMillisecond);

// Baseline: the same merge, but the map rebuilt cell by cell (every cell's log-density under every model).
void BM_MinorUpdateBaselinePerCellRebuild(benchmark::State& state) {
  const color::ColorMap map = seven_color_map();
  std::vector<Eigen::Vector3d> centres;
  for (int y = 0; y < 128; ++y)
    for (int cb = 0; cb < 128; ++cb)
      for (int cr = 0; cr < 128; ++cr)
        centres.emplace_back(color::cell_center_level(y, 7), color::cell_center_level(cb, 7),
                             color::cell_center_level(cr, 7));
  std::vector<color::Label> table(centres.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < centres.size(); ++i) {
      double best = -1e300;
      color::Label label = color::kUnknownLabel;
      for (const color::LabelledModel& model : map.models()) {
        const double density = color::log_density(model.model, centres[i]);
        if (density > best) best = density, label = model.label;
      }
      table[i] = label;
    }
    benchmark::DoNotOptimize(table.data());
  }
}
BENCHMARK(BM_MinorUpdateBaselinePerCellRebuild)->Unit(benchmark::kMillisecond);

}  // namespace
