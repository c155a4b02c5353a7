// The particle filter's per-frame step with 500 particles: predict (odometry with noise), update (likelihood of
// three landmarks, resampling) and both; beside the predict, the textbook one with std::normal_distribution;
// beside the landmark update, the line-point update the daemon and the learning sessions add to it.
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/localization/line_map.hpp"
#include "core/localization/particle_filter.hpp"
#include "core/world/field.hpp"

namespace {

using namespace autocolor;

const std::vector<localization::LandmarkObservation> kThreeLandmarks = {
    {{1350, 1950}, 2300, 0.9}, {{2850, 0}, 2900, -0.05}, {{1350, -1950}, 2350, -0.95}};

localization::ParticleFilter converged_filter(std::mt19937_64& rng, int particles) {
  localization::ParticleFilterOptions options;
  options.particle_count = static_cast<std::size_t>(particles);
  localization::ParticleFilter filter(options);
  filter.reset({0, 0, 0}, {100, 100, 0.1}, rng);
  return filter;
}

void BM_ParticleFilter_Predict(benchmark::State& state) {
  std::mt19937_64 rng(1);
  auto filter = converged_filter(rng, static_cast<int>(state.range(0)));
  for (auto _ : state) filter.predict({6, 0.5, 0.01}, rng);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ParticleFilter_Predict)->Arg(500);

// Baseline: the same motion model drawing its noise with std::normal_distribution.
void BM_ParticleFilter_PredictStdNormalDistribution(benchmark::State& state) {
  std::mt19937_64 rng(1);
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<double> x(n), y(n), theta(n);
  std::normal_distribution<double> normal(0, 1);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = 6 + 3.6 * normal(rng), dy = 0.5 + 3.6 * normal(rng), dt = 0.01 + 0.006 * normal(rng);
      const double c = std::cos(theta[i]), s = std::sin(theta[i]);
      x[i] += c * dx - s * dy;
      y[i] += s * dx + c * dy;
      theta[i] = world::normalize_angle(theta[i] + dt);
    }
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ParticleFilter_PredictStdNormalDistribution)->Arg(500);

void BM_ParticleFilter_UpdateThreeLandmarks(benchmark::State& state) {
  std::mt19937_64 rng(2);
  auto filter = converged_filter(rng, static_cast<int>(state.range(0)));
  for (auto _ : state) filter.update(kThreeLandmarks, rng);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ParticleFilter_UpdateThreeLandmarks)->Arg(500)->Arg(2000);

// 64 points seen on the lines ahead of a robot at the centre circle (the pipeline keeps at most 256 a frame).
void BM_ParticleFilter_UpdateLines(benchmark::State& state) {
  std::mt19937_64 rng(4);
  auto filter = converged_filter(rng, static_cast<int>(state.range(0)));
  world::FieldStructure field;
  world::add_standard_lines(field);
  const localization::LineMap lines(field);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 64; ++i) points.emplace_back(600 + 10 * i, -300 + 10 * i);  // along a 45° stretch ahead
  for (auto _ : state) filter.update_lines(points, lines, rng);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ParticleFilter_UpdateLines)->Arg(500);

void BM_ParticleFilter_PredictUpdateEstimate(benchmark::State& state) {
  std::mt19937_64 rng(3);
  auto filter = converged_filter(rng, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    filter.predict({6, 0.5, 0.01}, rng);
    filter.update(kThreeLandmarks, rng);
    benchmark::DoNotOptimize(filter.estimate());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ParticleFilter_PredictUpdateEstimate)->Arg(500);

}  // namespace
