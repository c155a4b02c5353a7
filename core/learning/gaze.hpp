#pragma once
// Where to point the head to learn a color from a pose: at the band of that color expected to give the most
// samples from the believed pose: its predicted pixels eroded by the margin the extraction will need (small
// beside a known neighbour band, which anchors the region; else growing with the position's uncertainty, the
// heading error being registered away), the most visible band when none is expected to survive. A band other
// objects hide beyond the extraction's limit is expected to give nothing: the learner rejects it (a goal 41%
// behind challenge-6's goalkeeper drew the head away from the beacon band the plan had chosen).

#include <optional>
#include <span>
#include <vector>

#include "core/learning/learned_colors.hpp"
#include "core/learning/sample_extraction.hpp"
#include "core/world/camera.hpp"
#include "core/world/field.hpp"

namespace autocolor::learning {

struct GazeOptions {
  double max_pan_rad = 1.0;
  double min_tilt_rad = -1.2, max_tilt_rad = 0.7;
  int anchored_margin_px = 2;
  std::vector<int> skipped_objects;  // indices into FieldStructure::objects whose bands are not looked at
};

struct Gaze {
  world::HeadAngles head;
  int object = -1, band = -1;  // the band looked at
  double visible_pixels = 0;   // predicted, occlusion included
  double occluded_share = 0;   // of the band's own silhouette in the image that other objects hide
  double expected_samples = 0;  // after the expected margin; 0 when hidden beyond the extraction's limit
};

// Nothing when no band of the color is in view with any allowed head angle. Not for green and white (scanned).
// `extraction`: the options the look's frames will be sampled with (its occlusion limit).
std::optional<Gaze> choose_gaze(const world::FieldStructure& field, const world::CameraIntrinsics& intrinsics,
                                const world::HeadGeometry& geometry, const world::Pose2D& body,
                                const PoseUncertainty& uncertainty, FieldColor color, const LearnedColors& known,
                                const ExtractionOptions& extraction, const GazeOptions& options = {});

// The body heading to turn to, in place at `position`, from which a head scan over `pans` x `tilts` is predicted
// to see the most line pixels left after a `margin_px` erosion (a line too thin or too far for the margin counts
// nothing), among `headings` evenly spaced turns that exclude `position.theta` itself. Nothing when no such turn
// sees any: the robot's start scan saw no white, and only the structure tells where the lines are.
std::optional<double> choose_line_scan_heading(const world::FieldStructure& field,
                                               const world::CameraIntrinsics& intrinsics,
                                               const world::HeadGeometry& geometry, const world::Pose2D& position,
                                               std::span<const double> pans, std::span<const double> tilts,
                                               int margin_px, int headings);

}  // namespace autocolor::learning
