// The simulated ERS-7's frame: scene → surfaces (with ground truth) → sensor → YCbCr, 208 × 160 on one core.
#include <functional>
#include <random>
#include <string>

#include <benchmark/benchmark.h>

#include "robot/scenario/scenario.hpp"
#include "robot/sim/frame_simulator.hpp"
#include "robot/sim/renderer.hpp"

namespace {

using namespace autocolor;

const scenario::Scenario& default_scenario() {
  static const scenario::Scenario scenario = scenario::load_scenario(std::string(AUTOCOLOR_SCENARIO_DIR) + "/default.json");
  return scenario;
}

// Views from random poses on the field, as an agent's run would see.
std::vector<world::CameraPose> camera_poses() {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> x(-2400, 2400), y(-1500, 1500), heading(-3.14, 3.14), pan(-1.2, 1.2),
      tilt(-0.6, 0.1);
  std::vector<world::CameraPose> poses;
  for (int i = 0; i < 64; ++i) poses.push_back(world::camera_pose({x(rng), y(rng), heading(rng)}, {pan(rng), tilt(rng)}));
  return poses;
}

void count_frame_rate(benchmark::State& state) {
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The whole frame: image plus labels and object ids.
void BM_SimulatedFrameWithGroundTruth(benchmark::State& state) {
  sim::FrameSimulator simulator(default_scenario());
  const auto poses = camera_poses();
  std::mt19937_64 rng(2);
  sim::SimulatedFrame frame;
  std::size_t i = 0;
  for (auto _ : state) {
    simulator.render(poses[i++ % poses.size()], {1000, 3500}, rng, frame);
    benchmark::DoNotOptimize(frame.image.data);
  }
  count_frame_rate(state);
}
BENCHMARK(BM_SimulatedFrameWithGroundTruth);

// Renders the surfaces of one random pose after another with `render`, a member of sim::SceneRenderer.
template <typename Render>
void render_surfaces(benchmark::State& state, Render render) {
  const sim::Scene scene(default_scenario());
  sim::SceneRenderer renderer(scene, {});
  const auto poses = camera_poses();
  sim::SurfaceImage surfaces;
  std::size_t i = 0;
  for (auto _ : state) {
    std::invoke(render, renderer, poses[i++ % poses.size()], surfaces);
    benchmark::DoNotOptimize(surfaces.material.data);
  }
  count_frame_rate(state);
}

// The geometry alone (surfaces, labels and ids come from it), fast path vs. the brute-force baseline.
void BM_SurfacesCulledAndIndexed(benchmark::State& state) { render_surfaces(state, &sim::SceneRenderer::render); }
BENCHMARK(BM_SurfacesCulledAndIndexed);

// Baseline: every pixel against every primitive, lines by world::FieldStructure::on_line.
void BM_SurfacesBruteForceBaseline(benchmark::State& state) {
  render_surfaces(state, &sim::SceneRenderer::render_brute_force);
}
BENCHMARK(BM_SurfacesBruteForceBaseline);

}  // namespace
