#include "core/learning/camera_calibration.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "core/learning/structure_view.hpp"

namespace autocolor::learning {

std::string CameraCalibrationOptions::validation_error() const {
  if (std::string error = look.validation_error(); !error.empty()) return "look: " + error;
  if (carpet_margin_px < 0 || line_margin_px < 0) return "carpet_margin_px and line_margin_px must be >= 0";
  if (min_line_pixels < 1 || min_line_pixels_per_ring < 1) return "min_line_pixels and min_line_pixels_per_ring must be >= 1";
  if (std::string error = response.validation_error(); !error.empty()) return "response: " + error;
  if (std::string error = estimate.validation_error(); !error.empty()) return "estimate: " + error;
  return {};
}

namespace {

// The frames of one surface and, per frame, where the structure puts it `margin_px` inside itself.
struct SurfaceViews {
  std::vector<color::YccImage> images;
  std::vector<cv::Mat1b> masks;
};

cv::Mat1b inner_mask(const StructureView& predicted, const Surface& surface, int margin_px) {
  cv::Mat1b mask = predicted.mask_of(surface);
  cv::erode(mask, mask, cv::getStructuringElement(cv::MORPH_RECT, {2 * margin_px + 1, 2 * margin_px + 1}));
  return mask;
}

world::CameraPose view_pose(const world::Pose2D& start, const world::HeadAngles& head,
                            const CameraCalibrationOptions& options) {
  return world::camera_pose(start, head, {}, options.head_geometry);
}

}  // namespace

CameraCalibration calibrate_camera(agent::VignettingCorrectedRobot& robot, const world::FieldStructure& field,
                                   const world::Pose2D& start, const CameraCalibrationOptions& options) {
  if (const std::string error = options.validation_error(); !error.empty())
    throw std::invalid_argument("CameraCalibrationOptions: " + error);
  if (robot.correction()) throw std::invalid_argument("calibrate_camera: the robot's frames are corrected already");
  const world::CameraIntrinsics intrinsics = robot.describe().intrinsics;
  const color::CameraResponseModel camera(options.response);
  const double started = robot.now();
  std::size_t frames = 0;
  const auto count = [&](const agent::CameraFrame&) { ++frames; };

  SurfaceViews carpet;
  for (const agent::CameraFrame& view : agent::settled_views(robot, options.look, count)) {
    carpet.images.push_back(view.image);
    carpet.masks.push_back(inner_mask(render_structure(field, intrinsics, view_pose(start, view.head, options)),
                                      Surface::carpet(), options.carpet_margin_px));
  }
  std::vector<color::UniformSurface> surfaces{{"carpet", carpet.images, carpet.masks}};
  color::VignettingEstimate estimate = color::estimate_vignetting(surfaces, camera, options.estimate);

  SurfaceViews lines;
  if (!(estimate.measured(0) && estimate.measured(1) && estimate.measured(2))) {
    for (double tilt : options.line_tilts_rad) {
      agent::HeadLook look = options.look;
      look.tilt_rad = tilt;
      look.pans_rad.clear();
      for (double pan : options.line_pans_rad) {
        const StructureView predicted = render_structure(field, intrinsics, view_pose(start, {pan, tilt}, options));
        if (cv::countNonZero(inner_mask(predicted, Surface::line(), options.line_margin_px)) >= options.min_line_pixels)
          look.pans_rad.push_back(pan);
      }
      if (look.pans_rad.empty()) continue;
      for (const agent::CameraFrame& view : agent::settled_views(robot, look, count)) {
        lines.images.push_back(view.image);
        lines.masks.push_back(inner_mask(render_structure(field, intrinsics, view_pose(start, view.head, options)),
                                         Surface::line(), options.line_margin_px));
      }
    }
    if (!lines.images.empty()) {
      surfaces.push_back({"lines", lines.images, lines.masks, options.min_line_pixels_per_ring});
      estimate = color::estimate_vignetting(surfaces, camera, options.estimate);
    }
  }
  CameraCalibration calibration{estimate, frames, lines.images.size(), robot.now() - started};
  if (calibration.estimate.ok)
    robot.set_correction(color::VignettingCorrection(calibration.estimate.vignetting, camera,
                                                     {intrinsics.width, intrinsics.height}));
  return calibration;
}

}  // namespace autocolor::learning
