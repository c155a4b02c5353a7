#pragma once
// Where the closing review looks at a learned color again: once the plan is done, each planned color is looked at
// on objects it was not learned from, from the sides most unlike those it was seen from (under a low sun the side
// turned away is another color). The candidates are turns in place and poses around each such object, facing it;
// of those from which the structure predicts enough samples, the one whose bearing from the object
// looked at differs most from every bearing seen, the nearest of those within a tolerance of it.
// Predicting a pose renders the structure once per band of the color, and a field has hundreds of candidates
// (heldout-10's eight-robot sessions spent minutes on them): a pose facing an object looks at that object, so its
// bearing is known before any rendering, and the choice predicts the poses in the order that settles it.

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "core/color/label.hpp"
#include "core/learning/appearance_review.hpp"
#include "core/learning/gaze.hpp"
#include "core/world/field.hpp"
#include "core/world/pose.hpp"
#include "core/world/route.hpp"

namespace autocolor::learning {

struct ReviewCandidate {
  world::Pose2D pose;
  double distance_mm = 0;  // from where the robot stands
  int object = -1;         // the object it faces; -1: a turn in place, which looks at whichever the gaze chooses
  // The least |bearing from the object looked at to the pose - a bearing seen|, radians; known beforehand when
  // facing an object.
  std::optional<double> sight_change = std::nullopt;
};

// The bearing from `object` to the pose's position (radians): which side of it the pose sees.
double sight_bearing(const world::FieldStructure& field, int object, const world::Pose2D& pose);

// The least |`bearing` - s| over the bearings `seen` (not empty), radians.
double sight_change(double bearing, std::span<const double> seen);

// The closing review's candidates for `color` from `here`: `options.closing_headings` turns in place, then poses
// at `options.ranges_mm` every 30 degrees around each object with a band of the color that is not skipped,
// facing it, where the body can stand. `seen`: the sight bearings the color was seen from.
std::vector<ReviewCandidate> review_candidates(const world::FieldStructure& field, const world::Router& router,
                                               const world::Pose2D& here, FieldColor color,
                                               std::span<const int> skipped_objects, std::span<const double> seen,
                                               const ReviewOptions& options);

// What a candidate's look is predicted from: the structure and the camera, the pose's uncertainty, the color
// and what is known, the extraction the look's frames will be sampled with, and the gaze's skipped objects.
struct ReviewLookModel {
  const world::FieldStructure& field;
  const world::CameraIntrinsics& intrinsics;
  const world::HeadGeometry& head_geometry;
  PoseUncertainty uncertainty;
  FieldColor color;
  const LearnedColors& known;
  const ExtractionOptions& extraction;
  const GazeOptions& gaze;
};

// A candidate's look predicted by choose_gaze from its pose (a pose facing an object looks at that object only):
// the sight change from `seen` of the object it shows, nothing when it is predicted fewer than
// `min_expected_samples` samples.
std::optional<double> predict_review_look(const ReviewLookModel& model, const ReviewCandidate& candidate,
                                          std::span<const double> seen, double min_expected_samples);

// A candidate's look predicted: the sight change of the object it would show enough of, nothing if none.
using ReviewPrediction = std::function<std::optional<double>(const ReviewCandidate&)>;

// The candidate to look from (see the top), its sight change set, predicting only the candidates that can change
// the choice; nothing when none is predicted to give enough.
std::optional<ReviewCandidate> choose_review_view(std::vector<ReviewCandidate> candidates,
                                                  const ReviewPrediction& predict, double sight_tolerance_rad);

}  // namespace autocolor::learning
