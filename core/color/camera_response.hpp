#pragma once
// What a small-sensor camera does to the light each pixel received before it delivers YCbCr: its color
// correction (modelled as a saturation boost away from luminance), clipping and the sRGB gamma. Undoing that
// gives back per-channel signals proportional to the light, where a lens's falloff is a plain per-channel gain.

#include <array>
#include <string>

#include <Eigen/Core>
#include <opencv2/core/matx.hpp>

#include "core/color/ycbcr.hpp"

namespace autocolor::color {

struct CameraResponse {
  // rgb + boost (rgb - luminance) in linear RGB: the ERS-7's, as the simulated camera applies it.
  double saturation_boost = 0.6;

  std::string validation_error() const;  // empty when valid
};

// A delivered pixel's linear signals before the boost, and which channels the camera clipped (those carry only
// a bound: a saturated blue's red at 0, a highlight's channels at the top).
struct LinearSignal {
  Eigen::Array3f rgb = Eigen::Array3f::Zero();  // 1 = the top code, before clipping
  std::array<bool, 3> clipped_low{}, clipped_high{};
};

// Both directions through tables; copyable, immutable after construction.
class CameraResponseModel {
 public:
  // Throws std::invalid_argument for an invalid response.
  explicit CameraResponseModel(const CameraResponse& response);

  LinearSignal to_linear(const cv::Vec3b& ycc) const;
  // The same from the pixel's RGB codes (0..255; values outside are clipped).
  LinearSignal to_linear(const Rgb& codes) const;
  // The pixel the camera delivers for `linear` (per channel; clipped, boosted and encoded as the camera does).
  // Channels flagged in `keep_low` / `keep_high` are delivered clipped whatever `linear` says.
  cv::Vec3b to_pixel(const Eigen::Array3f& linear, const std::array<bool, 3>& keep_low = {},
                     const std::array<bool, 3>& keep_high = {}) const;

  const CameraResponse& response() const { return response_; }

 private:
  CameraResponse response_;
  float boost_;
  std::array<float, 1021> decode_;  // sRGB code in quarter steps (0..255) → linear
  std::array<float, 4096> encode_;  // linear in 1/4095 steps → sRGB code 0..255
};

}  // namespace autocolor::color
