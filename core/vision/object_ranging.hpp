#pragma once
// Where a recognised object stands relative to the robot, from the image rows at which parts of known height
// appear (a beacon's band edges, a goal's top and bottom) and the camera model with the head angles.

#include <optional>
#include <span>

#include <Eigen/Core>

#include "core/world/camera.hpp"
#include "core/world/pose.hpp"

namespace autocolor::vision {

// An image row (continuous: row r's pixels span [r, r + 1)) where a part of the object at a known height appears.
struct HeightEdge {
  double v = 0;
  double height_mm = 0;
};

struct EdgeRanging {
  double distance_mm = 0;          // horizontal, from the camera to the visible surface, along `azimuth`
  double azimuth = 0;              // rad, direction of the column's ray in the robot frame
  double camera_height_mm = 0;     // the camera height the edges imply (checks the detection against the model)
  Eigen::Vector2d camera_xy = Eigen::Vector2d::Zero();  // camera position in the robot frame, mm
};

// The tangent of the elevation of the ray through pixel (u, v): its rise per millimetre of horizontal travel.
double ray_elevation_tan(const world::CameraIntrinsics& intrinsics, const world::CameraPose& camera_in_robot, double u,
                         double v);

// The horizontal distance at which the edges seen in column `u` lie on one vertical line. With two or more edges
// it uses the pair farthest apart in height (D = Δh / Δtan α: independent of the camera height); with one it
// uses the camera height (D = (h − z_c) / tan α). Nothing when the geometry is degenerate (edges at one
// elevation, a single edge at the camera's height, or a distance that is not positive).
std::optional<EdgeRanging> range_from_edges(const world::CameraIntrinsics& intrinsics,
                                            const world::CameraPose& camera_in_robot, double u,
                                            std::span<const HeightEdge> edges);

// Range and bearing from the robot body centre to the point `extra_depth_mm` beyond the visible surface
// along the ray (a cylinder's radius, half a goal's depth).
world::RangeBearing body_range_bearing(const EdgeRanging& ranging, double extra_depth_mm);

// The range change a one-row error in the image height of a part `height_mm` tall causes at `distance_mm`:
// D = f·H/h  ⇒  |dD/dh| = D² / (f·H). Used to set the measurement noise and test tolerances.
double range_error_per_pixel(const world::CameraIntrinsics& intrinsics, double distance_mm, double height_mm);

}  // namespace autocolor::vision
