#pragma once
// The camera calibrates its lens's falloff itself, before any color is learned: standing at the known start pose,
// it looks at the carpet near by, which the structure says fills most of the view and is one uniform surface,
// and fits color::estimate_vignetting over the pixels the structure predicts to be carpet.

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
  color::CameraResponse response;
  color::VignettingEstimateOptions estimate;
  world::HeadGeometry head_geometry;

  std::string validation_error() const;  // empty when valid
};

struct CameraCalibration {
  color::VignettingEstimate estimate;
  std::size_t frames = 0;   // taken for it
  double robot_seconds = 0;
};

// The robot must stand at `start`, with `robot` passing frames uncorrected. On success the correction is set on
// `robot`, so every later frame comes corrected; else `robot` is left as it was and the estimate says why.
// Throws std::invalid_argument for invalid options.
CameraCalibration calibrate_camera(agent::VignettingCorrectedRobot& robot, const world::FieldStructure& field,
                                   const world::Pose2D& start, const CameraCalibrationOptions& options = {});

}  // namespace autocolor::learning
