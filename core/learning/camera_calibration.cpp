#include "core/learning/camera_calibration.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "core/learning/structure_view.hpp"

namespace autocolor::learning {

std::string CameraCalibrationOptions::validation_error() const {
  if (std::string error = look.validation_error(); !error.empty()) return "look: " + error;
  if (carpet_margin_px < 0) return "carpet_margin_px must be >= 0";
  if (std::string error = response.validation_error(); !error.empty()) return "response: " + error;
  if (std::string error = estimate.validation_error(); !error.empty()) return "estimate: " + error;
  return {};
}

CameraCalibration calibrate_camera(agent::VignettingCorrectedRobot& robot, const world::FieldStructure& field,
                                   const world::Pose2D& start, const CameraCalibrationOptions& options) {
  if (const std::string error = options.validation_error(); !error.empty())
    throw std::invalid_argument("CameraCalibrationOptions: " + error);
  if (robot.correction()) throw std::invalid_argument("calibrate_camera: the robot's frames are corrected already");
  const world::CameraIntrinsics intrinsics = robot.describe().intrinsics;
  const color::CameraResponseModel camera(options.response);
  const double started = robot.now();
  std::size_t frames = 0;
  const std::vector<agent::CameraFrame> views =
      agent::settled_views(robot, options.look, [&](const agent::CameraFrame&) { ++frames; });

  std::vector<color::YccImage> images;
  std::vector<cv::Mat1b> carpet;
  const cv::Mat kernel =
      cv::getStructuringElement(cv::MORPH_RECT, {2 * options.carpet_margin_px + 1, 2 * options.carpet_margin_px + 1});
  for (const agent::CameraFrame& view : views) {
    const StructureView predicted =
        render_structure(field, intrinsics, world::camera_pose(start, view.head, {}, options.head_geometry));
    cv::Mat1b mask = predicted.mask_of(Surface::carpet());
    cv::erode(mask, mask, kernel);
    images.push_back(view.image);
    carpet.push_back(mask);
  }
  CameraCalibration calibration{color::estimate_vignetting(images, carpet, camera, options.estimate), frames,
                                robot.now() - started};
  if (calibration.estimate.ok)
    robot.set_correction(color::VignettingCorrection(calibration.estimate.vignetting, camera,
                                                     {intrinsics.width, intrinsics.height}));
  return calibration;
}

}  // namespace autocolor::learning
