#include "core/learning/structure_view.hpp"

#include <random>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "tests/learning/every_object_cast.hpp"
#include "tests/support/label_scene.hpp"

namespace autocolor::learning {
namespace {

const world::CameraIntrinsics kErs7;

TEST(SurfaceCode, RoundTripsEverySurface) {
  for (const Surface surface : {Surface{}, Surface::carpet(), Surface::line(), Surface::part(0, Surface::kBelowBands),
                                Surface::part(0, 0), Surface::part(7, 1), Surface::part(300, kMaxBandsPerObject - 1)})
    EXPECT_EQ(surface_of_code(surface_code(surface)), surface);
}

TEST(StructureView, AgreesWithIndependentRayCasterOverRandomPoses) {
  // tests/support's ray caster was written separately for the vision tests; both model the same solids
  // (banded cylinders, boxes, sphere, carpet with lines) but this one also has cylinder caps, which a camera
  // below the beacons' tops never sees. Pixel centres on a silhouette edge can differ by rounding only.
  const world::FieldStructure field = autocolor::test::legged_league_field();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(-2500, 2500), y(-1700, 1700), angle(-3.1, 3.1), tilt(-0.6, 0.1);
  long agree = 0, total = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const world::CameraPose camera = world::camera_pose({x(rng), y(rng), angle(rng)}, {0.8 * angle(rng) / 3.1, tilt(rng)});
    const StructureView view = render_structure(field, kErs7, camera);
    const autocolor::test::LabelScene truth = autocolor::test::render_label_scene(field, kErs7, camera);
    for (int v = 0; v < kErs7.height; ++v)
      for (int u = 0; u < kErs7.width; ++u) {
        ++total;
        const Surface surface = surface_of_code(view.surface(v, u));
        const bool same_object = surface.kind == SurfaceKind::ObjectPart ? surface.object == truth.object_index(v, u)
                                                                         : truth.object_index(v, u) == -1;
        agree += view.labels(v, u) == truth.labels(v, u) && same_object;
      }
  }
  EXPECT_GE(static_cast<double>(agree) / total, 0.9999);
}

// A field crowded with robots turned every way, seen from poses among them, some a few centimetres from a robot
// (its bounding corners partly behind the camera): the culled cast meets the same solid at the same depth at
// every pixel as testing every object at every pixel.
TEST(StructureView, CullingByImageExtentMeetsWhatTestingEveryObjectMeets) {
  world::FieldStructure field = autocolor::test::legged_league_field();
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> x(-2500, 2500), y(-1700, 1700), angle(-3.1, 3.1), tilt(-0.6, 0.3);
  for (int i = 0; i < 12; ++i)
    field.objects.push_back({.id = "robot", .kind = world::ObjectKind::Robot, .position = {x(rng), y(rng)},
                             .bands = {}, .width_mm = 180, .depth_mm = 300, .height_mm = 300, .facing_rad = angle(rng),
                             .is_landmark = false});
  long pixels = 0, hits = 0;
  for (int trial = 0; trial < 36; ++trial) {
    world::Pose2D body{x(rng), y(rng), angle(rng)};
    if (trial % 3 == 0) {  // just off a robot's side, facing it
      const world::FieldObject& robot = field.objects[field.objects.size() - 1 - static_cast<std::size_t>(trial % 12)];
      body = {robot.position.x() - 200 * std::cos(body.theta), robot.position.y() - 200 * std::sin(body.theta), body.theta};
    }
    const world::CameraPose camera = world::camera_pose(body, {0.9 * angle(rng) / 3.1, tilt(rng)});
    const StructureView view = render_structure(field, kErs7, camera);
    const test::NearestSolids oracle = test::cast_every_object(field, kErs7, camera);
    for (int v = 0; v < kErs7.height; ++v)
      for (int u = 0; u < kErs7.width; ++u) {
        const Surface surface = surface_of_code(view.surface(v, u));
        const int object = surface.kind == SurfaceKind::ObjectPart ? surface.object : -1;
        ASSERT_EQ(object, oracle.object(v, u)) << "trial " << trial << " pixel " << u << ", " << v;
        if (object >= 0) {
          ASSERT_FLOAT_EQ(view.depth_mm(v, u), static_cast<float>(oracle.depth_mm(v, u)));
        }
        ++pixels, hits += object >= 0;
      }
  }
  EXPECT_GT(hits, pixels / 20);  // the poses do see the objects
}

// The silhouettes counted in the full render are each object's pixels with every other object removed (testing
// every object at every pixel on a field of that object alone), band by band as the object rendered alone has them.
TEST(StructureView, SilhouetteCountsAreEachObjectAloneTestedAtEveryPixel) {
  const world::FieldStructure field = autocolor::test::legged_league_field();
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> x(-2500, 2500), y(-1700, 1700), angle(-3.1, 3.1), tilt(-0.6, 0.3);
  long silhouettes = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const world::CameraPose camera = world::camera_pose({x(rng), y(rng), angle(rng)}, {0.9 * angle(rng) / 3.1, tilt(rng)});
    const StructureView view = render_structure(field, kErs7, camera);
    for (int object = 0; object < static_cast<int>(field.objects.size()); ++object) {
      world::FieldStructure alone = field;
      alone.objects = {field.objects[static_cast<std::size_t>(object)]};
      const int oracle = cv::countNonZero(test::cast_every_object(alone, kErs7, camera).object == 0);
      const StructureView rendered_alone = render_object(field, object, kErs7, camera);
      int counted = 0;
      for (int band = Surface::kBelowBands; band < static_cast<int>(field.objects[object].bands.size()); ++band) {
        const Surface part = Surface::part(object, band);
        EXPECT_EQ(view.silhouette_pixels(part), cv::countNonZero(rendered_alone.mask_of(part)))
            << "trial " << trial << " object " << object << " band " << band;
        counted += view.silhouette_pixels(part);
      }
      EXPECT_EQ(counted, oracle) << "trial " << trial << " object " << object;
      silhouettes += counted > 0;
    }
  }
  EXPECT_GT(silhouettes, 20);  // the poses do see objects
}

TEST(StructureView, BeaconBandsStackAndDepthIsTheClosedFormDistance) {
  world::FieldStructure field;
  world::FieldObject beacon;
  beacon.id = "b";
  beacon.position = {1000, 0};
  beacon.radius_mm = 50;
  beacon.bands = {{FieldColor::Yellow, 200, 300}, {FieldColor::Pink, 300, 400}};
  field.objects.push_back(beacon);
  // Camera level at 260 mm + head geometry, looking along +x at the beacon.
  const world::CameraPose camera = world::camera_pose({}, {});
  const StructureView view = render_structure(field, kErs7, camera);
  const int u = kErs7.width / 2;
  // The centre column: a pixel at height z on the beacon's front is at v = cy - fy (z - zc) / d.
  const double d = 1000 - 50 - camera.position.x(), zc = camera.position.z();
  auto row_at = [&](double z) { return static_cast<int>(kErs7.cy() - kErs7.fy() * (z - zc) / d); };
  EXPECT_EQ(surface_of_code(view.surface(row_at(350), u)), Surface::part(0, 1));
  EXPECT_EQ(surface_of_code(view.surface(row_at(250), u)), Surface::part(0, 0));
  EXPECT_EQ(surface_of_code(view.surface(row_at(100), u)), Surface::part(0, Surface::kBelowBands));
  EXPECT_EQ(view.labels(row_at(100), u), color::label_of(FieldColor::White));  // the pole
  EXPECT_EQ(surface_of_code(view.surface(row_at(450), u)).kind, SurfaceKind::Nothing);
  const int v = row_at(250);
  const double ray_length = std::hypot(d, (kErs7.cy() - (v + 0.5)) / kErs7.fy() * d);
  EXPECT_NEAR(view.depth_mm(v, u), ray_length, 1.0);
  // Below the beacon's foot the camera sees the carpet.
  EXPECT_EQ(surface_of_code(view.surface(kErs7.height - 1, u)).kind, SurfaceKind::Carpet);
}

TEST(StructureView, RenderObjectIgnoresOccluders) {
  world::FieldStructure field = autocolor::test::legged_league_field();
  // A goal-sized box straight between the camera and the yellow goal.
  world::FieldObject wall;
  wall.id = "wall";
  wall.kind = world::ObjectKind::Robot;
  wall.position = {1500, 0};
  wall.width_mm = 400, wall.depth_mm = 100, wall.height_mm = 400;
  field.objects.push_back(wall);
  const world::CameraPose camera = world::camera_pose({0, 0, 0}, {});
  const int goal = 4;
  ASSERT_EQ(field.objects[goal].id, "goal-yellow");
  const int visible = cv::countNonZero(render_structure(field, kErs7, camera).mask_of(Surface::part(goal, 0)));
  const int alone = cv::countNonZero(render_object(field, goal, kErs7, camera).mask_of(Surface::part(goal, 0)));
  EXPECT_GT(alone, 0);
  EXPECT_LT(visible, alone / 2);
}

}  // namespace
}  // namespace autocolor::learning
