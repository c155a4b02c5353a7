#pragma once
// Turning what real cameras deliver into the robot's frames: YCbCr at the camera's resolution.

#include <opencv2/core/mat.hpp>

#include "core/color/ycbcr.hpp"
#include "core/world/camera.hpp"

namespace autocolor::sources {

// Resized (area averaging) to the intrinsics' size when it differs.
color::YccImage resize_to_camera(const color::YccImage& frame, const world::CameraIntrinsics& intrinsics);
// BGR (OpenCV's order) to YCbCr, then resized.
color::YccImage bgr_to_camera_frame(const cv::Mat& bgr, const world::CameraIntrinsics& intrinsics);

}  // namespace autocolor::sources
