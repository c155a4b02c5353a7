#pragma once
// A learned color seen again in another light. One look sees its objects lit one way: heldout-9's low sun lights
// a beacon's side turned to it twice as bright as the carpet and leaves the side turned away at a third, and a
// model learned from one side misses the other (pink recall 0.54-0.90 over the field). The session checks
// later views of the color's objects, registered as surely as a look, against the map: samples the map mostly
// does not call the color, of the hue that was learned (shading moves a surface's chroma along its direction
// from grey, a different light turns it a little: 16-17 degrees between heldout-9's sides of a pink band), are the
// color in another light and join its samples.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core/matx.hpp>

#include "core/color/color_map.hpp"
#include "core/color/label.hpp"
#include "core/learning/sample_extraction.hpp"

namespace autocolor::learning {

struct ReviewOptions {
  bool enabled = true;
  int max_margin_px = 4;         // only views registered by a band or the part's own blob, as a look's are
  double max_coverage = 0.6;     // of the view's samples the map already calls the color: more, nothing new
  double max_hue_deg = 25;       // between the (Cb, Cr) directions from grey of the view's and the learned medians
  // The view's chroma magnitude over the learned one's: a side lit at a third has about a third of the chroma.
  double min_chroma_ratio = 0.25, max_chroma_ratio = 4;
  double min_chroma = 12;        // levels from grey: a greyer median has no hue to compare (white, a blown-out face)
  int max_appearances = 4;       // per color, the first look's included
  // Each appearance weighs alike in the refit: a goal's first look gave 14 000 samples, a beacon's other side 80.
  std::size_t samples_per_appearance = 600;
  // Once the plan is done the session looks at each planned color on objects it was not learned from, up to this
  // many times, each from the side most unlike every side it was seen from (within this tolerance, the nearest):
  // turning in place to one of this many evenly spaced headings, or walking to a pose at one of these ranges from
  // such an object, where the structure predicts at least this many samples of it. Two looks were tried on
  // heldout-9's start 9 (pink learned 3.6 m away): 24 s more of robot time, and pink's recall the same, 0.84; in the
  // eighteenth session 1.00, but through yellow's look on the path the second look changed, not pink's own.
  int closing_looks = 1;
  int closing_headings = 8;
  std::vector<double> ranges_mm = {900, 1300};
  double min_expected_samples = 60;
  double sight_tolerance_rad = 0.5;

  std::string validation_error() const;  // empty when valid
};

struct AppearanceCheck {
  bool registered = false;       // anchored or by its own blob, within the margin
  double coverage = 0;           // of the view's samples the map calls the color
  double hue_difference_deg = 0;
  double chroma_ratio = 0;
  bool new_appearance = false;   // all of the options' conditions hold
  std::string message;           // for people
};

// Whether `view` (an accepted extraction of `color`) shows it in a light the map misses. `learned` are the samples
// its model was first fitted on (not empty).
AppearanceCheck check_appearance(const ExtractionResult& view, FieldColor color, const color::ColorMap& map,
                                 std::span<const cv::Vec3b> learned, const ReviewOptions& options);

}  // namespace autocolor::learning
