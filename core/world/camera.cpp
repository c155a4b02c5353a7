#include "core/world/camera.hpp"

#include <cmath>

namespace autocolor::world {

double CameraIntrinsics::fx() const { return 0.5 * width / std::tan(0.5 * horizontal_fov_rad); }
double CameraIntrinsics::fy() const { return 0.5 * height / std::tan(0.5 * vertical_fov_rad); }

namespace {
// Maps camera axes (x right, y down, z forward) to the axes of a head looking along +x with z up.
Eigen::Matrix3d head_from_camera_axes() {
  Eigen::Matrix3d axes;
  axes << 0, 0, 1,   // camera z (forward) → head x
      -1, 0, 0,      // camera x (right)   → head -y
      0, -1, 0;      // camera y (down)    → head -z
  return axes;
}
}  // namespace

CameraPose camera_pose(const Pose2D& body, const HeadAngles& head, const CameraJitter& jitter,
                       const HeadGeometry& geometry) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  // Body yaw, then the gait's shake, then pan about the vertical, then tilt about the head's left axis
  // (a positive tilt looks up, which is a negative rotation about +y).
  const Eigen::Matrix3d body_rotation = AngleAxisd(body.theta + jitter.yaw, Vector3d::UnitZ()).toRotationMatrix() *
                                        AngleAxisd(jitter.pitch, Vector3d::UnitY()).toRotationMatrix() *
                                        AngleAxisd(jitter.roll, Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d head_rotation = AngleAxisd(head.pan, Vector3d::UnitZ()).toRotationMatrix() *
                                        AngleAxisd(-head.tilt, Vector3d::UnitY()).toRotationMatrix();
  const Vector3d neck = Vector3d(body.x, body.y, geometry.neck_height_mm + jitter.height_mm) +
                        body_rotation * Vector3d(geometry.neck_forward_mm, 0, 0);
  CameraPose pose;
  pose.field_from_camera = body_rotation * head_rotation * head_from_camera_axes();
  pose.position = neck + body_rotation * head_rotation * Vector3d(geometry.camera_forward_mm, 0, 0);
  return pose;
}

std::optional<Eigen::Vector2d> project(const CameraIntrinsics& intrinsics, const CameraPose& pose,
                                       const Eigen::Vector3d& field_point) {
  const Eigen::Vector3d in_camera = pose.field_from_camera.transpose() * (field_point - pose.position);
  if (in_camera.z() <= 1e-6) return std::nullopt;
  return Eigen::Vector2d(intrinsics.cx() + intrinsics.fx() * in_camera.x() / in_camera.z(),
                         intrinsics.cy() + intrinsics.fy() * in_camera.y() / in_camera.z());
}

Eigen::Vector3d pixel_ray(const CameraIntrinsics& intrinsics, const CameraPose& pose, double u, double v) {
  return PixelRays(intrinsics, pose)(u, v);
}

PixelRays::PixelRays(const CameraIntrinsics& intrinsics, const CameraPose& pose)
    : field_from_camera_(pose.field_from_camera),
      cx_(intrinsics.cx()),
      cy_(intrinsics.cy()),
      fx_(intrinsics.fx()),
      fy_(intrinsics.fy()) {}

Eigen::Vector3d PixelRays::operator()(double u, double v) const {
  return (field_from_camera_ * Eigen::Vector3d((u - cx_) / fx_, (v - cy_) / fy_, 1.0)).normalized();
}

std::optional<Eigen::Vector3d> intersect_plane(const CameraIntrinsics& intrinsics, const CameraPose& pose, double u,
                                               double v, double height_mm) {
  const Eigen::Vector3d ray = pixel_ray(intrinsics, pose, u, v);
  if (std::abs(ray.z()) < 1e-9) return std::nullopt;
  const double t = (height_mm - pose.position.z()) / ray.z();
  if (t <= 0) return std::nullopt;
  return pose.position + t * ray;
}

}  // namespace autocolor::world
