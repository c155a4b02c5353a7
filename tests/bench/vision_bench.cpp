// The per-frame vision path at 208 × 160, stage by stage and whole: segment, regions (against OpenCV's connected
// components per label, the baseline), objects with range and bearing, and the full frame with a 500-particle
// filter step. Frames: ray-cast field scenes painted with camera-like noise, segmented by a nearest-color map.
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include "core/localization/observations.hpp"
#include "core/localization/particle_filter.hpp"
#include "core/vision/pipeline.hpp"
#include "tests/support/label_scene.hpp"
#include "tests/support/synthetic_colors.hpp"

namespace {

using namespace autocolor;

struct VisionFixture {
  world::FieldStructure field = test::legged_league_field();
  world::CameraIntrinsics intrinsics;
  color::ColorMap map = test::nearest_color_map();
  std::vector<color::YccImage> frames;
  std::vector<color::LabelImage> labels;  // the map's output for each frame
  std::vector<world::HeadAngles> heads;

  VisionFixture() {
    std::mt19937_64 rng(20);
    std::uniform_real_distribution<double> x(-2400, 2400), y(-1600, 1600), heading(-3.1, 3.1), pan(-1.2, 1.2),
        tilt(-0.4, 0.05);
    for (int i = 0; i < 32; ++i) {
      const world::HeadAngles head{pan(rng), tilt(rng)};
      const auto scene =
          test::render_label_scene(field, intrinsics, world::camera_pose({x(rng), y(rng), heading(rng)}, head));
      // Noise of 12 levels a channel puts ≈1.5% of pixels beyond the map's radius: speckle, as in a real frame.
      frames.push_back(test::paint_labels(scene.labels, 12, rng));
      labels.push_back(map.apply(frames.back()));
      heads.push_back(head);
    }
  }
};

const VisionFixture& fixture() {
  static const VisionFixture instance;
  return instance;
}

void BM_Segment_ColorMapApply(benchmark::State& state) {
  const auto& f = fixture();
  color::LabelImage out(f.intrinsics.height, f.intrinsics.width);
  std::size_t i = 0;
  for (auto _ : state) {
    f.map.apply(f.frames[i++ % f.frames.size()], out);
    benchmark::DoNotOptimize(out.data);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Segment_ColorMapApply);

void BM_Regions_RunLengthUnionFind(benchmark::State& state) {
  const auto& f = fixture();
  vision::RegionExtractor extractor(f.intrinsics.width, f.intrinsics.height);
  std::size_t i = 0, regions = 0;
  for (auto _ : state) {
    extractor.extract(f.labels[i++ % f.labels.size()]);
    regions += extractor.regions().size();
  }
  state.counters["regions_per_frame"] = static_cast<double>(regions) / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Regions_RunLengthUnionFind);

// Baseline: cv::connectedComponentsWithStats, 8-connectivity, once per label present in the frame.
void BM_Regions_OpenCvConnectedComponentsPerLabel(benchmark::State& state) {
  const auto& f = fixture();
  cv::Mat1b mask;
  cv::Mat1i components, stats;
  cv::Mat1d centroids;
  std::size_t i = 0, regions = 0;
  for (auto _ : state) {
    const color::LabelImage& labels = f.labels[i++ % f.labels.size()];
    for (int label = 0; label < static_cast<int>(color::kFieldColorCount); ++label) {
      cv::compare(labels, label, mask, cv::CMP_EQ);
      regions += static_cast<std::size_t>(cv::connectedComponentsWithStats(mask, components, stats, centroids, 8, CV_32S) - 1);
    }
  }
  state.counters["regions_per_frame"] = static_cast<double>(regions) / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Regions_OpenCvConnectedComponentsPerLabel);

void BM_Objects_RecognizeAndRange(benchmark::State& state) {
  const auto& f = fixture();
  std::vector<vision::RegionExtractor> extracted;
  for (const auto& labels : f.labels) {
    extracted.emplace_back(f.intrinsics.width, f.intrinsics.height);
    extracted.back().extract(labels);
  }
  vision::ObjectRecognizer recognizer(f.field, f.intrinsics);
  vision::FrameObjects objects = recognizer.make_output();
  std::size_t i = 0, detections = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % f.labels.size();
    recognizer.recognize(extracted[k], f.labels[k], f.heads[k], objects);
    detections += objects.detections.size();
  }
  state.counters["objects_per_frame"] = static_cast<double>(detections) / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Objects_RecognizeAndRange);

void BM_VisionPipeline_SegmentRegionsObjects(benchmark::State& state) {
  const auto& f = fixture();
  vision::VisionPipeline pipeline(f.field, f.intrinsics);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % f.frames.size();
    benchmark::DoNotOptimize(pipeline.process(f.frames[k], f.map, f.heads[k]).detections.size());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VisionPipeline_SegmentRegionsObjects);

// The whole per-frame path: vision, landmark observations, and a 500-particle predict + update.
void BM_FullFrame_VisionAndParticleFilter(benchmark::State& state) {
  const auto& f = fixture();
  vision::VisionPipeline pipeline(f.field, f.intrinsics);
  localization::ParticleFilter filter;
  std::mt19937_64 rng(21);
  filter.reset({0, 0, 0}, {300, 300, 0.3}, rng);
  std::vector<localization::LandmarkObservation> observations;
  observations.reserve(f.field.objects.size());
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % f.frames.size();
    localization::landmark_observations(pipeline.process(f.frames[k], f.map, f.heads[k]), f.field, observations);
    filter.predict({6, 0, 0.01}, rng);
    filter.update(observations, rng);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FullFrame_VisionAndParticleFilter);

}  // namespace
