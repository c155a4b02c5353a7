#include "robot/sim/renderer.hpp"

#include <random>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "robot/scenario/scenario.hpp"

namespace autocolor::sim {
namespace {

scenario::Scenario default_scenario() {
  return scenario::load_scenario(std::string(AUTOCOLOR_SCENARIO_DIR) + "/default.json");
}

TEST(Scene, GroundIndexAgreesWithTheFieldsLineTest) {
  const scenario::Scenario scenario = default_scenario();
  const GroundIndex index(scenario.field, {}, scenario.room);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(-3000, 3000), y(-2000, 2000), jitter(-20, 20);
  int on_line = 0, disagreements = 0;
  for (int i = 0; i < 200000; ++i) {
    // Half the points near a line's edge, where a wrong index would show.
    Eigen::Vector2d p(x(rng), y(rng));
    if (i % 2 == 0) p = {2700 + jitter(rng), y(rng)};
    const bool expected = scenario.field.on_line(p);
    on_line += expected;
    disagreements += index.on_line(static_cast<float>(p.x()), static_cast<float>(p.y())) != expected;
  }
  EXPECT_GT(on_line, 10000);
  // The index tests in float, the field in double: they may differ only within float rounding of an edge
  // (~1e-4 mm at 3 m), which a uniform point hits about once in 10^5.
  EXPECT_LE(disagreements, 5);
}

TEST(Scene, FastRendererMatchesBruteForceRayCasting) {
  const scenario::Scenario scenario = default_scenario();
  const Scene scene(scenario);
  SceneRenderer renderer(scene, {});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(-2600, 2600), y(-1700, 1700), heading(-3.14, 3.14), pan(-1.4, 1.4),
      tilt(-1.0, 0.5);
  SurfaceImage fast, brute;
  long differing = 0, total = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const world::CameraPose camera = world::camera_pose({x(rng), y(rng), heading(rng)}, {pan(rng), tilt(rng)});
    renderer.render(camera, fast);
    renderer.render_brute_force(camera, brute);
    differing += cv::countNonZero(fast.material != brute.material) + cv::countNonZero(fast.object_id != brute.object_id);
    total += fast.material.total();
    EXPECT_LT(cv::norm(fast.shade, brute.shade, cv::NORM_INF), 1e-4);
  }
  // Both trace the same primitives; float rounding at line edges is the only allowed difference.
  EXPECT_LE(differing, total / 10000);
}

TEST(Scene, ASolidPartlyBehindTheCameraIsDrawnWhereBruteForceDrawsIt) {
  // Beside the yellow goal (x 2700..3000, y -400..400) and turning: the goal's box straddles the camera's plane, the
  // case the renderer culls by clipping the box at that plane.
  const scenario::Scenario scenario = default_scenario();
  const Scene scene(scenario);
  SceneRenderer renderer(scene, {});
  const BoxSolid& goal = scene.boxes().front();
  ASSERT_EQ(goal.id, kFirstObjectId + 4);  // goal-yellow, the fifth field object
  SurfaceImage fast, brute;
  int straddling_views_showing_it = 0;
  for (int degrees = 0; degrees <= 90; degrees += 5) {
    for (double tilt : {0.0, -0.3}) {
      const world::CameraPose camera = world::camera_pose({2350, 200, degrees * 3.14159265 / 180}, {0, tilt});
      int behind = 0;
      for (const Eigen::Vector3f& corner : scene.bounding_corners(goal))
        behind += (corner.cast<double>() - camera.position).dot(camera.field_from_camera.col(2)) < 0;
      renderer.render(camera, fast);
      renderer.render_brute_force(camera, brute);
      EXPECT_LE(cv::countNonZero(fast.object_id != brute.object_id), 2) << degrees << " deg";
      if (behind > 0 && behind < 8 && cv::countNonZero(brute.object_id == goal.id) > 100) ++straddling_views_showing_it;
    }
  }
  EXPECT_GE(straddling_views_showing_it, 3);
}

TEST(Scene, ObjectsAppearWhereTheCameraModelProjectsThem) {
  const scenario::Scenario scenario = default_scenario();
  const Scene scene(scenario);
  SceneRenderer renderer(scene, {});
  SurfaceImage surfaces;
  const world::CameraIntrinsics intrinsics;
  for (std::size_t i = 0; i < scenario.field.objects.size(); ++i) {
    const world::FieldObject& object = scenario.field.objects[i];
    SCOPED_TRACE(object.id);
    // Stand 1 m in front of the object, on the field side, and look straight at its middle.
    const Eigen::Vector2d towards_centre = -object.position.normalized();
    const Eigen::Vector2d from = object.position + 1000 * towards_centre;
    const world::Pose2D body{from.x(), from.y(), std::atan2(-towards_centre.y(), -towards_centre.x())};
    const double middle = object.kind == world::ObjectKind::Beacon ? 350 : 0.5 * object.top_mm();
    world::HeadAngles head{0, 0};
    head.tilt = std::atan2(middle - 300, 1000);
    const world::CameraPose camera = world::camera_pose(body, head);
    renderer.render(camera, surfaces);
    const auto pixel = world::project(intrinsics, camera, {object.position.x(), object.position.y(), middle});
    ASSERT_TRUE(pixel.has_value());
    const int col = static_cast<int>(pixel->x()), row = static_cast<int>(pixel->y());
    ASSERT_TRUE(col >= 0 && col < intrinsics.width && row >= 0 && row < intrinsics.height);
    EXPECT_EQ(surfaces.object_id(row, col), kFirstObjectId + i);
    color::LabelImage labels;
    surfaces.labels(scene.materials(), labels);
    EXPECT_TRUE(object.has_color(static_cast<color::FieldColor>(labels(row, col))));
  }
}

}  // namespace
}  // namespace autocolor::sim
