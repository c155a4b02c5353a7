#pragma once
// Where to point the head to learn a color from a pose: at the band of that color that shows the most pixels
// from the believed pose, preferring bands with a known neighbour on their object (it anchors the region).

#include <optional>

#include "core/learning/learned_colors.hpp"
#include "core/world/camera.hpp"
#include "core/world/field.hpp"

namespace autocolor::learning {

struct GazeOptions {
  double max_pan_rad = 1.0;
  double min_tilt_rad = -1.2, max_tilt_rad = 0.7;
  double unanchored_weight = 0.5;  // a band without a known neighbour counts this share of its pixels
};

struct Gaze {
  world::HeadAngles head;
  int object = -1, band = -1;  // the band looked at
  double visible_pixels = 0;   // predicted, occlusion included
};

// Nothing when no band of the color can be brought into view. Not for green and white (scanned in place).
std::optional<Gaze> choose_gaze(const world::FieldStructure& field, const world::CameraIntrinsics& intrinsics,
                                const world::HeadGeometry& geometry, const world::Pose2D& body, FieldColor color,
                                const LearnedColors& known, const GazeOptions& options = {});

}  // namespace autocolor::learning
