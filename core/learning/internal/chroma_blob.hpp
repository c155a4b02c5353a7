#pragma once
// The image blob of a one-colored surface whose color is not known yet, found from the image alone: shading
// scales a surface's chroma (Cb, Cr from neutral 128) towards zero but keeps its direction, so the pixels whose
// chroma points the way the predicted region's core does are that surface, whichever of its faces they are on.
// A far goal's prediction is often one goal-width off; the background and the carpet around it are gray or
// green, so this blob registers it where the known colors (all around it, never on it) cannot.

#include <optional>

#include <opencv2/core/mat.hpp>

#include "core/color/ycbcr.hpp"

namespace autocolor::learning::internal {

struct ChromaBlobOptions {
  double core_share = 0.3;        // the core: the region inside its box shrunk to this share of width and height
  double min_saturation = 20;     // chroma length (levels) of the core below which its direction means nothing
  double max_angle_rad = 0.26;    // a pixel's chroma within this angle (15°) of the core's...
  double min_length_share = 0.4, max_length_share = 2.5;  // ...and this share of its length (faces 2.5x darker)
  double min_core_agreement = 0.6;  // of the core's pixels must match its chroma (known colors never do), else
                                    // it straddles surfaces
};

// Pixels of `frame` in `allowed` (255: not a known color) whose chroma matches the median chroma of the allowed
// pixels of `region`'s core, or nothing when that core is empty, gray, or not mostly of one chroma.
std::optional<cv::Mat1b> chroma_blob(const color::YccImage& frame, const cv::Mat1b& region, const cv::Mat1b& allowed,
                                     const ChromaBlobOptions& options);

}  // namespace autocolor::learning::internal
