// The structure's prediction of a view (render_structure: every pixel's surface, depth and label), which the
// learner computes for every look, gaze and review frame, on heldout-10's field (six landmarks, a ball and eight
// robots) from its start poses looking at the field: culled by each object's image extent, beside the baseline
// of testing every object at every pixel (the prediction before the fourteenth session); and every band's
// unoccluded silhouette.
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include "core/learning/structure_view.hpp"
#include "robot/scenario/scenario.hpp"
#include "tests/learning/every_object_cast.hpp"

namespace {

using namespace autocolor;

struct ViewFixture {
  scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/heldout-10.json");
  world::CameraIntrinsics intrinsics;
  std::vector<world::CameraPose> cameras;

  ViewFixture() {
    for (const world::Pose2D& start : scene.start_poses)
      for (double pan : {-0.8, 0.0, 0.8}) cameras.push_back(world::camera_pose(start, {pan, -0.2}));
  }
};

// Every object's parts: its bands and what is below them.
std::vector<learning::Surface> every_band(const world::FieldStructure& field) {
  std::vector<learning::Surface> parts;
  for (std::size_t i = 0; i < field.objects.size(); ++i)
    for (int band = learning::Surface::kBelowBands; band < static_cast<int>(field.objects[i].bands.size()); ++band)
      parts.push_back(learning::Surface::part(static_cast<int>(i), band));
  return parts;
}

void BM_RenderStructureCulled(benchmark::State& state) {
  const ViewFixture fixture;
  std::size_t next = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        learning::render_structure(fixture.scene.field, fixture.intrinsics, fixture.cameras[next++ % fixture.cameras.size()]));
  state.counters["objects"] = static_cast<double>(fixture.scene.field.objects.size());
}
BENCHMARK(BM_RenderStructureCulled)->Unit(benchmark::kMillisecond);

// Baseline: the nearest solid only (no carpet, lines or labels), every object tested at every pixel.
void BM_CastEveryObjectAtEveryPixel(benchmark::State& state) {
  const ViewFixture fixture;
  std::size_t next = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(learning::test::cast_every_object(fixture.scene.field, fixture.intrinsics,
                                                               fixture.cameras[next++ % fixture.cameras.size()]));
  state.counters["objects"] = static_cast<double>(fixture.scene.field.objects.size());
}
BENCHMARK(BM_CastEveryObjectAtEveryPixel)->Unit(benchmark::kMillisecond);

// Every band's unoccluded silhouette (for the occluded share of each surface sampled): counted in the one render,
// beside the baseline of rendering each object alone once per band (the extraction before the eighteenth session).
// `silhouettes(fixture, camera)` gives the pixels of every band's silhouette from one camera.
template <typename Silhouettes>
void count_silhouettes(benchmark::State& state, Silhouettes silhouettes) {
  const ViewFixture fixture;
  std::size_t next = 0;
  long pixels = 0;
  for (auto _ : state) pixels += silhouettes(fixture, fixture.cameras[next++ % fixture.cameras.size()]);
  benchmark::DoNotOptimize(pixels);
}

void BM_SilhouettesCountedInTheRender(benchmark::State& state) {
  count_silhouettes(state, [](const ViewFixture& fixture, const world::CameraPose& camera) {
    const learning::StructureView view = learning::render_structure(fixture.scene.field, fixture.intrinsics, camera);
    long pixels = 0;
    for (const learning::Surface& part : every_band(fixture.scene.field)) pixels += view.silhouette_pixels(part);
    return pixels;
  });
}
BENCHMARK(BM_SilhouettesCountedInTheRender)->Unit(benchmark::kMillisecond);

void BM_SilhouettesEachObjectRenderedAlone(benchmark::State& state) {
  count_silhouettes(state, [](const ViewFixture& fixture, const world::CameraPose& camera) {
    benchmark::DoNotOptimize(learning::render_structure(fixture.scene.field, fixture.intrinsics, camera));
    long pixels = 0;
    for (const learning::Surface& part : every_band(fixture.scene.field))
      pixels += cv::countNonZero(
          learning::render_object(fixture.scene.field, part.object, fixture.intrinsics, camera).mask_of(part));
    return pixels;
  });
}
BENCHMARK(BM_SilhouettesEachObjectRenderedAlone)->Unit(benchmark::kMillisecond);

}  // namespace
