// One frame of the learning session's review (looking around after a walk, the closing looks): every surface of
// the planned colors for their appearances, and white's best surface for its pool, on the default field from its
// start poses with a labelled map. One structure render and one map pass for all of them (the eighteenth
// session), beside the baseline of a second extraction for white (the seventeenth session's pool).
#include <cstddef>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/learning/sample_extraction.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/frame_simulator.hpp"
#include "tests/support/sim_baseline_map.hpp"

namespace {

using namespace autocolor;
using world::FieldColor;

constexpr FieldColor kPlanned[] = {FieldColor::Pink, FieldColor::Yellow, FieldColor::Blue};
constexpr FieldColor kPlannedAndWhite[] = {FieldColor::Pink, FieldColor::Yellow, FieldColor::Blue, FieldColor::White};

struct ReviewFrameFixture {
  scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/default.json");
  color::ColorMap map = test::train_baseline_map(scene, 10);
  world::CameraIntrinsics intrinsics;
  std::vector<learning::BelievedView> views;
  std::vector<color::YccImage> frames;

  ReviewFrameFixture() {
    sim::FrameSimulator simulator(scene);
    std::mt19937_64 rng(3);
    for (const world::Pose2D& start : scene.start_poses)
      for (double pan : {-0.8, 0.0, 0.8}) {
        const learning::BelievedView view{start, {pan, -0.2}, {30, 0.03}, {}};
        sim::SimulatedFrame frame;
        simulator.render(world::camera_pose(view.body, view.head, {}, view.geometry), scene.lighting.at(0.0), rng,
                         frame);
        views.push_back(view);
        frames.push_back(frame.image.clone());
      }
  }
};

void BM_ReviewFrameOneExtraction(benchmark::State& state) {
  const ReviewFrameFixture fixture;
  std::size_t next = 0;
  for (auto _ : state) {
    const std::size_t i = next++ % fixture.frames.size();
    std::vector<std::vector<learning::ExtractionResult>> surfaces = learning::extract_each_surface(
        fixture.scene.field, fixture.intrinsics, fixture.views[i], fixture.frames[i], kPlannedAndWhite, &fixture.map);
    benchmark::DoNotOptimize(learning::most_samples_taken(surfaces.back()));
  }
  state.counters["frames"] = static_cast<double>(fixture.frames.size());
}
BENCHMARK(BM_ReviewFrameOneExtraction)->Unit(benchmark::kMillisecond);

// Baseline: the planned colors' surfaces, then white extracted again on its own.
void BM_ReviewFrameWhiteExtractedAgain(benchmark::State& state) {
  const ReviewFrameFixture fixture;
  std::size_t next = 0;
  for (auto _ : state) {
    const std::size_t i = next++ % fixture.frames.size();
    benchmark::DoNotOptimize(learning::extract_each_surface(fixture.scene.field, fixture.intrinsics, fixture.views[i],
                                                            fixture.frames[i], kPlanned, &fixture.map));
    benchmark::DoNotOptimize(learning::extract_color_samples(fixture.scene.field, fixture.intrinsics, fixture.views[i],
                                                             fixture.frames[i], FieldColor::White, &fixture.map));
  }
  state.counters["frames"] = static_cast<double>(fixture.frames.size());
}
BENCHMARK(BM_ReviewFrameWhiteExtractedAgain)->Unit(benchmark::kMillisecond);

}  // namespace
