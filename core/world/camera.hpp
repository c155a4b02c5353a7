#pragma once
// The ERS-7's camera: a pinhole on the tip of the nose, moved by the body pose and the head's pan and tilt.
// Camera frame: x to the right of the image, y down, z along the optical axis (OpenCV's convention).

#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/world/pose.hpp"

namespace autocolor::world {

struct CameraIntrinsics {
  int width = 208, height = 160;
  double horizontal_fov_rad = deg_to_rad(56.9), vertical_fov_rad = deg_to_rad(45.2);

  double fx() const;
  double fy() const;
  double cx() const { return 0.5 * width; }
  double cy() const { return 0.5 * height; }
};

// Where the head sits on a standing ERS-7 (mm): the neck's tilt axis above the carpet and ahead of the body
// centre, and the camera's distance ahead of that axis along the head.
struct HeadGeometry {
  double neck_height_mm = 260;
  double neck_forward_mm = 70;
  double camera_forward_mm = 80;
};

struct HeadAngles {
  double pan = 0;   // rad, left positive
  double tilt = 0;  // rad, up positive
};

// The legged gait's shake of the camera on top of the commanded head angles.
struct CameraJitter {
  double pitch = 0, roll = 0, yaw = 0;  // rad
  double height_mm = 0;
};

// The camera's pose in the field frame (z up, carpet at z = 0).
struct CameraPose {
  Eigen::Matrix3d field_from_camera = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // mm
};

CameraPose camera_pose(const Pose2D& body, const HeadAngles& head, const CameraJitter& jitter = {},
                       const HeadGeometry& geometry = {});

// The pixel (u right, v down; pixel centres at half-integers) where a field point appears, or nothing when it is
// behind the camera. The pixel may lie outside the image.
std::optional<Eigen::Vector2d> project(const CameraIntrinsics& intrinsics, const CameraPose& pose,
                                       const Eigen::Vector3d& field_point);

// Unit direction in the field frame of the ray through pixel (u, v).
Eigen::Vector3d pixel_ray(const CameraIntrinsics& intrinsics, const CameraPose& pose, double u, double v);

// pixel_ray for many pixels of one view, the focal lengths (two tangents) computed once, not per pixel.
class PixelRays {
 public:
  PixelRays(const CameraIntrinsics& intrinsics, const CameraPose& pose);
  Eigen::Vector3d operator()(double u, double v) const;

 private:
  Eigen::Matrix3d field_from_camera_;
  double cx_, cy_, fx_, fy_;
};

// Where the ray through pixel (u, v) meets the plane z = height_mm, or nothing when it points away from it.
std::optional<Eigen::Vector3d> intersect_plane(const CameraIntrinsics& intrinsics, const CameraPose& pose, double u,
                                               double v, double height_mm = 0);

}  // namespace autocolor::world
