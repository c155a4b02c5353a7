#include "core/color/camera_response.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace autocolor::color {
namespace {

double srgb_decode(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}
double srgb_encode(double linear) {
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
}

}  // namespace

std::string CameraResponse::validation_error() const {
  if (!(saturation_boost >= 0 && saturation_boost <= 3)) return "saturation_boost must lie in [0, 3]";
  return {};
}

CameraResponseModel::CameraResponseModel(const CameraResponse& response)
    : boost_(static_cast<float>(response.saturation_boost)) {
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
    const auto code = static_cast<float>(codes[static_cast<std::size_t>(c)]);
    signal.clipped_low[static_cast<std::size_t>(c)] = code <= kClipMarginCodes;
    signal.clipped_high[static_cast<std::size_t>(c)] = code >= 255.0f - kClipMarginCodes;
    boosted[c] = decode(code);
  }
  const float light = luminance(boosted[0], boosted[1], boosted[2]);
  signal.rgb = (boosted + boost_ * light) / (1.0f + boost_);
  return signal;
}

}  // namespace autocolor::color
