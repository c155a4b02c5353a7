#pragma once
// Registering the predicted view by the colors already known: the image shift that best aligns the surfaces the
// structure predicts in known colors (carpet, lines, known bands) with what the current map finds in the frame,
// near the target. Corrects the heading error (a near-uniform image shift) when no band of the target's object
// is known; what remains is the parallax of the position error.

#include <optional>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace autocolor::learning::internal {

struct ViewRegistrationOptions {
  int max_shift_x_px = 60, max_shift_y_px = 24;
  int context_px = 24;        // the window around the target's box that is compared, beyond the search range
  double min_gain = 0.02;     // the best shift must agree on this share more pixels than the average shift
  double min_known_share = 0.1;  // of the window's predicted pixels that are known colors: less has no anchor
};

// `predicted` and `observed` hold one class per pixel: a known color's label, or 255 for anything else (what
// the structure predicts in an unknown color, background; what the map leaves unknown). Returns the shift
// (observed = predicted + shift) with the highest share of agreeing pixels, or nothing when the window has too
// little known color or the best shift does not stand out from the average over the search range.
std::optional<cv::Point> register_view(const cv::Mat1b& predicted, const cv::Mat1b& observed, const cv::Rect& target,
                                       const ViewRegistrationOptions& options);

}  // namespace autocolor::learning::internal
