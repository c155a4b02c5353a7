// The per-frame loop (segment, regions, objects, landmark observations, particle-filter step) must not allocate
// after warm-up. This binary counts every global operator new.
#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include <gtest/gtest.h>

#include "core/localization/observations.hpp"
#include "core/localization/particle_filter.hpp"
#include "core/vision/pipeline.hpp"
#include "tests/support/label_scene.hpp"
#include "tests/support/synthetic_colors.hpp"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace autocolor {
namespace {

TEST(VisionLoop, AllocatesNothingAfterWarmUp) {
  const world::FieldStructure field = test::legged_league_field();
  const world::CameraIntrinsics intrinsics;
  const color::ColorMap map = test::nearest_color_map();
  std::mt19937_64 scene_rng(1);
  // Frames of different scenes, so that region and object counts vary from frame to frame.
  std::vector<color::YccImage> frames;
  std::vector<world::HeadAngles> heads;
  std::uniform_real_distribution<double> x(-2000, 2000), y(-1500, 1500), heading(-3, 3), pan(-1, 1);
  for (int i = 0; i < 10; ++i) {
    const world::HeadAngles head{pan(scene_rng), -0.2};
    const auto scene = test::render_label_scene(field, intrinsics,
                                                world::camera_pose({x(scene_rng), y(scene_rng), heading(scene_rng)}, head));
    frames.push_back(test::paint_labels(scene.labels, 12, scene_rng));
    heads.push_back(head);
  }
  vision::VisionPipeline pipeline(field, intrinsics);
  localization::ParticleFilter filter;
  std::mt19937_64 filter_rng(2);
  filter.reset({0, 0, 0}, {100, 100, 0.1}, filter_rng);
  std::vector<localization::LandmarkObservation> observations;
  observations.reserve(field.objects.size());
  std::size_t detections = 0;
  auto step = [&](std::size_t i) {
    const auto& objects = pipeline.process(frames[i % frames.size()], map, heads[i % heads.size()]);
    localization::landmark_observations(objects, field, observations);
    filter.predict({5, 0, 0.01}, filter_rng);
    filter.update(observations, filter_rng);
    detections += objects.detections.size();
  };
  for (std::size_t i = 0; i < frames.size(); ++i) step(i);  // warm-up
  const long before = allocations.load();
  for (std::size_t i = 0; i < 100; ++i) step(i);
  EXPECT_EQ(allocations.load() - before, 0);
  const long probe_before = allocations.load();
  const std::vector<int> probe(10);  // the counter sees allocations at all
  EXPECT_EQ(allocations.load() - probe_before, 1);
  EXPECT_GT(detections, 100u) << "the loop must actually see objects for the count to mean anything";
}

}  // namespace
}  // namespace autocolor
