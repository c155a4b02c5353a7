// The closing review's choice of where to look at a color again, on heldout-10's field (eight robots hide the
// bands; every prediction renders the structure once per band of the color): predicting the candidates in the
// order that settles the choice, beside the baseline of predicting every one of them (what the thirteenth
// session's first version did) and choosing by the same rule. Counter `predictions`: candidates rendered.
#include <algorithm>
#include <optional>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/learning/gaze.hpp"
#include "core/learning/learned_colors.hpp"
#include "core/learning/review_view.hpp"
#include "robot/scenario/scenario.hpp"

namespace {

using namespace autocolor;

struct ReviewFixture {
  scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/heldout-10.json");
  world::Router router{scene.field};
  learning::LearnedColors known;
  world::CameraIntrinsics intrinsics;
  learning::ReviewOptions review;
  std::vector<int> learned_from;  // the first pink object, as if pink's look had sampled it
  const std::vector<double> seen = {0.5};  // the first look saw its object from this bearing
  std::vector<learning::ReviewCandidate> candidates;
  int predictions = 0;

  ReviewFixture() {
    for (std::size_t i = 0; i < scene.field.objects.size() && learned_from.empty(); ++i)
      for (const world::ColorBand& band : scene.field.objects[i].bands)
        if (band.color == world::FieldColor::Pink) learned_from = {static_cast<int>(i)};
    candidates = learning::review_candidates(scene.field, router, scene.start_poses.front(), world::FieldColor::Pink,
                                             learned_from, seen, review);
  }

  std::optional<double> predict(const learning::ReviewCandidate& candidate) {
    ++predictions;
    const learning::GazeOptions gaze{.skipped_objects = learned_from};
    const learning::ExtractionOptions extraction;
    const world::HeadGeometry head;
    const learning::ReviewLookModel model{scene.field, intrinsics, head, {40, 0.05}, world::FieldColor::Pink,
                                          known, extraction, gaze};
    return learning::predict_review_look(model, candidate, seen, review.min_expected_samples);
  }
};

void BM_ReviewViewOrderedPredictions(benchmark::State& state) {
  ReviewFixture fixture;
  for (auto _ : state) {
    fixture.predictions = 0;
    benchmark::DoNotOptimize(learning::choose_review_view(
        fixture.candidates, [&](const learning::ReviewCandidate& c) { return fixture.predict(c); },
        fixture.review.sight_tolerance_rad));
  }
  state.counters["candidates"] = static_cast<double>(fixture.candidates.size());
  state.counters["predictions"] = fixture.predictions;
}
BENCHMARK(BM_ReviewViewOrderedPredictions)->Unit(benchmark::kMillisecond);

// Baseline: every candidate predicted, then the most change and the nearest within the tolerance of it.
void BM_ReviewViewEveryCandidatePredicted(benchmark::State& state) {
  ReviewFixture fixture;
  for (auto _ : state) {
    fixture.predictions = 0;
    double most_change = -1;
    std::vector<std::optional<double>> changes;
    for (const learning::ReviewCandidate& candidate : fixture.candidates) {
      changes.push_back(fixture.predict(candidate));
      if (changes.back()) most_change = std::max(most_change, *changes.back());
    }
    const learning::ReviewCandidate* best = nullptr;
    for (std::size_t i = 0; i < changes.size(); ++i)
      if (changes[i] && *changes[i] >= most_change - fixture.review.sight_tolerance_rad &&
          (!best || fixture.candidates[i].distance_mm < best->distance_mm))
        best = &fixture.candidates[i];
    benchmark::DoNotOptimize(best);
  }
  state.counters["candidates"] = static_cast<double>(fixture.candidates.size());
  state.counters["predictions"] = fixture.predictions;
}
BENCHMARK(BM_ReviewViewEveryCandidatePredicted)->Unit(benchmark::kMillisecond);

}  // namespace
