#pragma once
// What a small-sensor camera does to the light each pixel received before it delivers YCbCr: its color
// correction (modelled as a saturation boost away from luminance), clipping and the sRGB gamma. Undoing that
// gives back per-channel signals proportional to the light, where a lens's falloff is a plain per-channel gain.

#include <algorithm>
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
  // A code this close to either end of 0..255 is taken as clipped: YCbCr's rounding moves a clipped channel by
  // up to about 1.5 codes when it is converted back to RGB.
  static constexpr float kClipMarginCodes = 2.0f;

  // Throws std::invalid_argument for an invalid response.
  explicit CameraResponseModel(const CameraResponse& response);

  LinearSignal to_linear(const cv::Vec3b& ycc) const;
  // The same from the pixel's RGB codes (0..255; values outside are clipped).
  LinearSignal to_linear(const Rgb& codes) const;

  // One channel through the sRGB curve, both ways: an RGB code (clipped to 0..255) to linear, and linear
  // (clipped to 0..1) to its code.
  float decode(float code) const { return decode_[static_cast<std::size_t>(std::clamp(code, 0.0f, 255.0f) * 4 + 0.5f)]; }
  float encode(float linear) const {
    return encode_[static_cast<std::size_t>(std::clamp(linear, 0.0f, 1.0f) * (encode_.size() - 1) + 0.5f)];
  }
  float boost() const { return boost_; }

 private:
  float boost_;
  std::array<float, 1021> decode_;  // sRGB code in quarter steps (0..255) → linear
  std::array<float, 4096> encode_;  // linear in 1/4095 steps → sRGB code 0..255
};

// The boost keeps luminance (its weights sum to 1), so a boosted pixel's luminance is its signal's.
inline float luminance(float r, float g, float b) { return 0.2126f * r + 0.7152f * g + 0.0722f * b; }

}  // namespace autocolor::color
