#include "core/world/camera.hpp"

#include <random>

#include <gtest/gtest.h>

namespace autocolor::world {
namespace {

const CameraIntrinsics kErs7;
const HeadGeometry kHead;

TEST(Camera, FocalLengthsFollowFromFieldOfView) {
  // A ray at half the field of view lands exactly on the image border.
  EXPECT_NEAR(kErs7.fx() * std::tan(kErs7.horizontal_fov_rad / 2), 104.0, 1e-9);
  EXPECT_NEAR(kErs7.fy() * std::tan(kErs7.vertical_fov_rad / 2), 80.0, 1e-9);
}

TEST(Camera, LevelHeadLooksAlongBodyHeadingAtCameraHeight) {
  const CameraPose pose = camera_pose({100, 200, std::numbers::pi / 2}, {});
  EXPECT_NEAR(pose.position.x(), 100, 1e-9);
  EXPECT_NEAR(pose.position.y(), 200 + kHead.neck_forward_mm + kHead.camera_forward_mm, 1e-9);
  EXPECT_NEAR(pose.position.z(), kHead.neck_height_mm, 1e-9);
  const auto centre = project(kErs7, pose, pose.position + Eigen::Vector3d(0, 1000, 0));
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), kErs7.cx(), 1e-9);
  EXPECT_NEAR(centre->y(), kErs7.cy(), 1e-9);
  // A point to the robot's left (-x when facing +y) appears left of centre; a point above appears above.
  EXPECT_LT(project(kErs7, pose, pose.position + Eigen::Vector3d(-100, 1000, 0))->x(), kErs7.cx());
  EXPECT_LT(project(kErs7, pose, pose.position + Eigen::Vector3d(0, 1000, 100))->y(), kErs7.cy());
  EXPECT_FALSE(project(kErs7, pose, pose.position + Eigen::Vector3d(0, -1000, 0)));
}

TEST(Camera, TiltedDownCentreRayHitsGroundAtClosedFormDistance) {
  const double tilt = -deg_to_rad(30);
  const CameraPose pose = camera_pose({}, {0, tilt});
  // The camera sits camera_forward along the tilted head: height neck - c*sin(30°), ahead neck_forward + c*cos(30°).
  const double height = kHead.neck_height_mm - kHead.camera_forward_mm * std::sin(-tilt);
  const double ahead = kHead.neck_forward_mm + kHead.camera_forward_mm * std::cos(tilt);
  const auto hit = intersect_plane(kErs7, pose, kErs7.cx(), kErs7.cy());
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->x(), ahead + height / std::tan(-tilt), 1e-6);
  EXPECT_NEAR(hit->y(), 0, 1e-9);
}

TEST(Camera, ProjectInvertsPixelRayOverRandomPoses) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1), u(0, 208), v(0, 160), depth(200, 5000);
  for (int i = 0; i < 500; ++i) {
    const CameraPose pose = camera_pose({1000 * unit(rng), 1000 * unit(rng), 3 * unit(rng)},
                                        {1.5 * unit(rng), 0.6 * unit(rng)}, {0.05 * unit(rng), 0.05 * unit(rng), 0, 5});
    const double pu = u(rng), pv = v(rng);
    const Eigen::Vector3d point = pose.position + depth(rng) * pixel_ray(kErs7, pose, pu, pv);
    const auto pixel = project(kErs7, pose, point);
    ASSERT_TRUE(pixel);
    EXPECT_NEAR(pixel->x(), pu, 1e-6);
    EXPECT_NEAR(pixel->y(), pv, 1e-6);
  }
}

TEST(Camera, PanRotatesViewAboutVertical) {
  const CameraPose pose = camera_pose({}, {std::numbers::pi / 2, 0});
  // Panned 90° left, the optical axis points along +y.
  EXPECT_NEAR((pose.field_from_camera * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
}

}  // namespace
}  // namespace autocolor::world
