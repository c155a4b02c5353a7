#pragma once
// Where a color can be learned, from the structure alone: the geometric check of the feasibility model.
//
// The structure rule: a colored part (band) of an object offers its color to a robot that knows `known` when
// every part touching it on that object has a color in `known` (a beacon's band touches its other band, and its
// lowest band touches the white pole). The learner takes the pixels of the band's projected region; a touching
// part of an unknown color spills into that region under any pose error and cannot be told apart.
// On the legged-league field every pink band touches a yellow or blue band, so pink is never learnable first;
// the goals' single-colored parts make yellow and blue learnable with only the scanned colors known.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/planning/color_set.hpp"
#include "core/world/camera.hpp"
#include "core/world/field.hpp"
#include "core/world/pose.hpp"

namespace autocolor::planning {

// When a band counts as seen well enough to learn from.
struct ViewOptions {
  world::CameraIntrinsics intrinsics;
  world::HeadGeometry head_geometry;
  // Head pans tried at each pose (rad, left positive). Only the body heading by default: the paper's 12 heading
  // cells mean the heading decides what is seen, and the learner looks straight ahead.
  std::vector<double> head_pans_rad = {0.0};
  double min_tilt_rad = world::deg_to_rad(-55), max_tilt_rad = world::deg_to_rad(30);  // the ERS-7 head's range
  double min_range_mm = 250, max_range_mm = 4000;  // nearer: the gait's jitter smears it; farther: too few pixels
  double min_inside_share = 0.85;  // of the band's projected box inside the image ("fully or mostly within")
  double min_area_px = 60;         // of the band's projected box inside the image
  // What the learner keeps of a band beside a known one: its box eroded by the anchored margin on every side
  // must still hold this many pixels (learning::ExtractionOptions: a 2 px margin, 30 pixels a frame; twice
  // that, because the robot stands anywhere in the cell: at 40, pink bands kept 25-28 pixels where it stood).
  double erosion_px = 2, min_eroded_area_px = 60;
  // The share of the object's silhouette other objects may hide, estimated over sight lines across it (each
  // hiding the band from its bottom up to where the line over the occluder's top meets it). The learner rejects
  // a part hidden by more than learning::ExtractionOptions::max_occluded_share (35%): a margin below that,
  // because the robot looks from where it stood, not from the cell's centre. Nine lines, each blocked or not,
  // with no margin, passed cells at 3 of 9 (33%) where the goals were 36% hidden where the robot stood
  // (heldout-1, 3 of 15 global plans); three lines called every pose 50-80° off the axis of challenge-6's goal
  // occluded (at most 22% hidden to the learner).
  double max_hidden_share = 0.30;
  // A band touching another band of its object is learned anchored by that band: the neighbour's blob must be
  // found within the anchor search (learning::ExtractionOptions::anchor_search_px) of where the believed pose
  // puts it, i.e. its shift must not exceed the search plus the band's width. A position error e across the line
  // of sight at camera range r shifts it by fx·e/r pixels, so a band too near is not usable: at 0.35-0.38 m,
  // 210-243 mm of error put challenge-5's pink beacon out of the image (the two Unanchored global failures).
  // e is the tail of the learning session's position error at a look (95th percentile 188 mm over the 135
  // planned looks of challenge-5's 15 starts, all planners).
  double anchor_search_px = 40;
  double look_position_error_mm = 200;

  // Empty when valid, else what is wrong.
  std::string validation_error() const;
};

// How one band of one object appears from a pose.
struct BandView {
  int object = -1, band = -1;  // indices into FieldStructure::objects and FieldObject::bands
  world::HeadAngles head;      // the head angles it was seen with
  double range_mm = 0;         // from the camera to the object's axis, on the carpet plane
  double area_px = 0;          // projected box inside the image
  double eroded_area_px = 0;   // of that box eroded by the options' erosion_px
  double inside_share = 0;     // of the projected box inside the image
  Eigen::Vector2d box_min_px = Eigen::Vector2d::Zero(), box_max_px = Eigen::Vector2d::Zero();  // projected box
  double hidden_share = 0;     // of its silhouette that other objects hide (sight lines across it)
  bool occluded = false;       // hidden_share above max_hidden_share
  bool anchor_reachable = true;  // no touching band, or the pose error keeps it within the anchor search
  bool usable = false;         // all of the options' conditions hold
};

// Whether band `band` of `object` offers its color to a robot knowing `known` (the structure rule above).
bool band_offers_color(const world::FieldObject& object, int band, ColorSet known);

// The view of band `band` of object `object` from the body pose with the head panned by `pan_rad` and tilted
// to centre the band vertically.
BandView view_band(const world::FieldStructure& field, int object, int band, const world::Pose2D& body,
                   double pan_rad, const ViewOptions& options);

// Every usable view (over the options' head pans) of a band of color `color`, regardless of what is known.
std::vector<BandView> usable_views(const world::FieldStructure& field, FieldColor color, const world::Pose2D& body,
                                   const ViewOptions& options);

// The best (largest) usable view of a band that offers `color` to a robot knowing `known`, or nothing.
std::optional<BandView> best_learnable_view(const world::FieldStructure& field, FieldColor color, ColorSet known,
                                            const world::Pose2D& body, const ViewOptions& options);

}  // namespace autocolor::planning
