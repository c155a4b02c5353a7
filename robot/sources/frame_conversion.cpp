#include "robot/sources/frame_conversion.hpp"

#include <opencv2/imgproc.hpp>

namespace autocolor::sources {

color::YccImage resize_to_camera(const color::YccImage& frame, const world::CameraIntrinsics& intrinsics) {
  if (frame.cols == intrinsics.width && frame.rows == intrinsics.height) return frame;
  color::YccImage resized;
  cv::resize(frame, resized, cv::Size(intrinsics.width, intrinsics.height), 0, 0, cv::INTER_AREA);
  return resized;
}

color::YccImage bgr_to_camera_frame(const cv::Mat& bgr, const world::CameraIntrinsics& intrinsics) {
  cv::Mat3b small;
  if (bgr.cols == intrinsics.width && bgr.rows == intrinsics.height) small = bgr;
  else cv::resize(bgr, small, cv::Size(intrinsics.width, intrinsics.height), 0, 0, cv::INTER_AREA);
  return color::bgr_image_to_ycc(small);
}

}  // namespace autocolor::sources
