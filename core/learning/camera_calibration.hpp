#pragma once
// The camera calibrates its lens's falloff itself, before any color is learned: standing at the known start pose,
// it looks at the carpet near by, which the structure says fills most of the view and is one uniform surface,
// and fits color::estimate_vignetting over the pixels the structure predicts to be carpet. A channel the carpet
// cannot show (its red clips at 0 under the camera's boost, and in a dim hall its blue too) is measured on the
// white lines, where the head can see enough of them from the start pose.

#include <vector>

#include "core/agent/corrected_robot.hpp"
#include "core/agent/settled_views.hpp"
#include "core/color/vignetting.hpp"
#include "core/world/field.hpp"

namespace autocolor::learning {

struct CameraCalibrationOptions {
  // The near carpet: tilted down, to both sides and ahead.
  agent::HeadLook look{{-0.8, 0.0, 0.8}, -0.6};
  // Predicted carpet this far (px) from any other predicted surface only: the start pose's small error and the
  // lines' blurred edges stay out of the fit.
  int carpet_margin_px = 3;
  // The lines: the head at each of these looks whose render predicts at least `min_line_pixels` of line this far
  // inside the lines (a 25 mm line a metre away is 1-2 px deep in the image: only near ones and ones seen along
  // their length are kept), one settled frame each; a ring of r² needs `min_line_pixels_per_ring` of them.
  std::vector<double> line_pans_rad = {-1.5, -1.2, -0.9, -0.6, -0.3, 0.0, 0.3, 0.6, 0.9, 1.2, 1.5};
  std::vector<double> line_tilts_rad = {-0.2, -0.6, -0.9};
  int line_margin_px = 1;
  int min_line_pixels = 20;
  std::size_t min_line_pixels_per_ring = 30;
  color::CameraResponse response;
  color::VignettingEstimateOptions estimate;
  world::HeadGeometry head_geometry;

  std::string validation_error() const;  // empty when valid
};

struct CameraCalibration {
  color::VignettingEstimate estimate;
  std::size_t frames = 0;   // taken for it
  std::size_t line_views = 0;  // looks at the lines, taken when the carpet left a channel unmeasured
  double robot_seconds = 0;
};

// The robot must stand at `start`, with `robot` passing frames uncorrected. On success the correction is set on
// `robot`, so every later frame comes corrected; else `robot` is left as it was and the estimate says why.
// Throws std::invalid_argument for invalid options.
CameraCalibration calibrate_camera(agent::VignettingCorrectedRobot& robot, const world::FieldStructure& field,
                                   const world::Pose2D& start, const CameraCalibrationOptions& options = {});

}  // namespace autocolor::learning
