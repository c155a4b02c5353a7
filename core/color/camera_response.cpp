#include "core/color/camera_response.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace autocolor::color {
namespace {

// A code this close to either end of 0..255 is taken as clipped: YCbCr's rounding moves a clipped channel by up
// to about 1.5 codes when it is converted back to RGB.
constexpr double kClipMarginCodes = 2.0;

double srgb_decode(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}
double srgb_encode(double linear) {
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
}

float luminance(const Eigen::Array3f& rgb) { return 0.2126f * rgb[0] + 0.7152f * rgb[1] + 0.0722f * rgb[2]; }

}  // namespace

std::string CameraResponse::validation_error() const {
  if (!(saturation_boost >= 0 && saturation_boost <= 3)) return "saturation_boost must lie in [0, 3]";
  return {};
}

CameraResponseModel::CameraResponseModel(const CameraResponse& response)
    : response_(response), boost_(static_cast<float>(response.saturation_boost)) {
  if (const std::string error = response.validation_error(); !error.empty())
    throw std::invalid_argument("CameraResponse: " + error);
  for (std::size_t i = 0; i < decode_.size(); ++i)
    decode_[i] = static_cast<float>(srgb_decode(static_cast<double>(i) / (4.0 * 255.0)));
  for (std::size_t i = 0; i < encode_.size(); ++i)
    encode_[i] = static_cast<float>(255.0 * srgb_encode(static_cast<double>(i) / (encode_.size() - 1)));
}

LinearSignal CameraResponseModel::to_linear(const cv::Vec3b& ycc) const {
  return to_linear(ycc_to_rgb({static_cast<double>(ycc[0]), static_cast<double>(ycc[1]), static_cast<double>(ycc[2])}));
}

LinearSignal CameraResponseModel::to_linear(const Rgb& rgb) const {
  const std::array<double, 3> codes{rgb.r, rgb.g, rgb.b};
  LinearSignal signal;
  Eigen::Array3f boosted;
  for (int c = 0; c < 3; ++c) {
    const double code = std::clamp(codes[static_cast<std::size_t>(c)], 0.0, 255.0);
    signal.clipped_low[static_cast<std::size_t>(c)] = code <= kClipMarginCodes;
    signal.clipped_high[static_cast<std::size_t>(c)] = code >= 255.0 - kClipMarginCodes;
    boosted[c] = decode_[static_cast<std::size_t>(std::lround(4.0 * code))];
  }
  // The boost keeps luminance (its weights sum to 1), so the boosted pixel's luminance is the signal's.
  const float light = luminance(boosted);
  signal.rgb = (boosted + boost_ * light) / (1.0f + boost_);
  return signal;
}

cv::Vec3b CameraResponseModel::to_pixel(const Eigen::Array3f& linear, const std::array<bool, 3>& keep_low,
                                        const std::array<bool, 3>& keep_high) const {
  const float light = luminance(linear);
  const float top = static_cast<float>(encode_.size() - 1);
  std::array<double, 3> codes{};
  for (int c = 0; c < 3; ++c) {
    const auto k = static_cast<std::size_t>(c);
    float boosted = std::clamp(linear[c] + boost_ * (linear[c] - light), 0.0f, 1.0f);
    if (keep_low[k]) boosted = 0;
    if (keep_high[k]) boosted = 1;
    codes[k] = encode_[static_cast<std::size_t>(boosted * top + 0.5f)];
  }
  const Ycc ycc = rgb_to_ycc({codes[0], codes[1], codes[2]});
  return {clamp_to_byte(ycc.y), clamp_to_byte(ycc.cb), clamp_to_byte(ycc.cr)};
}

}  // namespace autocolor::color
