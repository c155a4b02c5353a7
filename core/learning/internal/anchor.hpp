#pragma once
// Registering a predicted band by a known band of the same object: the known band's blob in the segmented
// frame, compared with where the structure predicts it, gives the shift (and scale) the pose error caused.

#include <optional>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace autocolor::learning::internal {

struct AnchorOptions {
  int search_px = 40;
  int min_pixels = 12;
  double min_scale = 0.6, max_scale = 1.6;  // of the observed blob's size to the prediction's, else not the band
  // When set, the pose bounds the scale to 1 ± this: a blob whose two edges on an axis imply more (but not less
  // than min_scale) has grown onto something of its chroma touching it on one side (heldout-5's cardboard box
  // behind the yellow goal), so that axis keeps the predicted size and aligns the edge nearer its prediction.
  // Unset: a scale within [min_scale, max_scale] is taken, one beyond rejects the blob.
  std::optional<double> max_scale_error;
};

// Maps predicted pixel coordinates to observed ones per axis: observed = offset + scale * predicted.
struct AxisAlignment {
  double scale = 1, offset = 0;
};
struct Registration {
  AxisAlignment x, y;
  cv::Point2d shift(const cv::Point2d& at) const { return {x.offset + (x.scale - 1) * at.x, y.offset + (y.scale - 1) * at.y}; }
};

// `predicted`: the known band's predicted pixels (255); `observed`: pixels the current map gives its color.
// Picks the observed blob nearest the prediction within the search window whose size is plausible and aligns
// the boxes on the edges neither the image border nor the prediction's clipping makes unreliable (one edge when
// the other is cut, or when `max_scale_error` says the blob overflows).
std::optional<Registration> register_by_anchor(const cv::Mat1b& predicted, const cv::Mat1b& observed,
                                               const AnchorOptions& options);

// Moves a mask by a registration (nearest neighbour).
cv::Mat1b apply_registration(const cv::Mat1b& mask, const Registration& registration);

}  // namespace autocolor::learning::internal
