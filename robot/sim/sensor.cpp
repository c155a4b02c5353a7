#include "robot/sim/sensor.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "robot/sim/illuminant.hpp"

namespace autocolor::sim {
namespace {

// Inverse of the standard normal CDF (Acklam's rational approximation, relative error < 1.2e-9).
double normal_quantile(double p) {
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01, -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  constexpr double low = 0.02425;
  if (p < low) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - low) return -normal_quantile(1 - p);
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

double srgb_encode(double linear) {
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
}

// std::clamp(x, 0, 1) by value, which the compiler turns into vector min/max (std::clamp's references into branches).
float clamp_unit(float x) { return std::min(std::max(x, 0.0f), 1.0f); }
float clamp_byte(float x) { return std::min(std::max(x, 0.0f), 255.0f); }

// Five standard normal draws per 64-bit word of the generator (12 bits each, through a quantile table).
class GaussianStream {
 public:
  GaussianStream(std::mt19937_64& rng, const std::array<float, 4096>& table) : rng_(rng), table_(table) {}
  float next() {
    if (left_ == 0) {
      bits_ = rng_();
      left_ = 5;
    }
    const float value = table_[bits_ & 4095u];
    bits_ >>= 12;
    --left_;
    return value;
  }
  // The next `count` draws, in order.
  void fill(float* out, std::size_t count) {
    std::size_t i = 0;
    while (i < count && left_ > 0) out[i++] = next();
    for (; i + 5 <= count; i += 5) {  // whole words
      std::uint64_t bits = rng_();
      for (std::size_t k = 0; k < 5; ++k, bits >>= 12) out[i + k] = table_[bits & 4095u];
    }
    while (i < count) out[i++] = next();
  }

 private:
  std::mt19937_64& rng_;
  const std::array<float, 4096>& table_;
  std::uint64_t bits_ = 0;
  int left_ = 0;
};

}  // namespace

CameraSensor::CameraSensor(const world::CameraIntrinsics& intrinsics, const SensorOptions& options)
    : options_(options), width_(intrinsics.width), height_(intrinsics.height) {
  const Eigen::Vector3d calibration_light = illuminant_rgb(options.calibration.cct_k);
  const Eigen::Vector3d raw_of_white = calibration_light.cwiseProduct(options.channel_sensitivity);
  exposure_ = static_cast<float>(options.raw_white / (options.calibration.lux * raw_of_white.y()));
  for (int c = 0; c < 3; ++c)
    white_balance_gain_[c] = static_cast<float>(options.output_white / (options.raw_white * raw_of_white[c] / raw_of_white.y()));

  const auto pixels = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  for (auto& plane : vignetting_) plane.resize(pixels);
  const double corner_r2 = intrinsics.cx() * intrinsics.cx() + intrinsics.cy() * intrinsics.cy();
  for (int row = 0; row < height_; ++row) {
    for (int col = 0; col < width_; ++col) {
      const double du = col + 0.5 - intrinsics.cx(), dv = row + 0.5 - intrinsics.cy();
      const double r2 = (du * du + dv * dv) / corner_r2;
      for (std::size_t c = 0; c < 3; ++c)
        vignetting_[c][static_cast<std::size_t>(row * width_ + col)] =
            static_cast<float>(1.0 - (1.0 - options.corner_gain[static_cast<Eigen::Index>(c)]) * r2);
    }
  }
  noise_.resize(3 * static_cast<std::size_t>(width_));
  for (auto& plane : plane_) plane.resize(static_cast<std::size_t>(width_));
  for (auto& plane : reflected_) plane.resize(static_cast<std::size_t>(width_));
  for (std::size_t i = 0; i < encode_.size(); ++i)
    encode_[i] = static_cast<float>(255.0 * srgb_encode(static_cast<double>(i) / (encode_.size() - 1)));
  for (std::size_t i = 0; i < gaussian_.size(); ++i)
    gaussian_[i] = static_cast<float>(normal_quantile((static_cast<double>(i) + 0.5) / gaussian_.size()));
}

void CameraSensor::expose(const SurfaceImage& surfaces, const std::vector<Material>& materials,
                          const scenario::Lighting& lighting, std::mt19937_64& rng, color::YccImage& out) {
  out.create(height_, width_);
  const Eigen::Vector3f light = illuminant_rgb(lighting.cct_k).cast<float>();
  const Eigen::Array3f per_reflectance = light.array() * options_.channel_sensitivity.cast<float>().array() *
                                         static_cast<float>(lighting.lux) * exposure_;
  assert(materials.size() <= material_raw_[0].size());  // material indices are bytes
  for (std::size_t m = 0; m < materials.size(); ++m) {
    const Eigen::Array3f raw = materials[m].reflectance.array() * per_reflectance;
    for (std::size_t c = 0; c < 3; ++c) material_raw_[c][m] = raw[static_cast<Eigen::Index>(c)];
  }

  const float electrons = static_cast<float>(options_.full_well_electrons);
  const float read_variance = static_cast<float>(options_.read_noise_electrons * options_.read_noise_electrons);
  const float top_index = static_cast<float>(encode_.size() - 1);
  const float boost = static_cast<float>(options_.saturation_boost);
  const float gain_r = white_balance_gain_[0], gain_g = white_balance_gain_[1], gain_b = white_balance_gain_[2];
  const float *raw_r = material_raw_[0].data(), *raw_g = material_raw_[1].data(), *raw_b = material_raw_[2].data();
  const float* encode = encode_.data();
  float* noise = noise_.data();
  float *reflected_r = reflected_[0].data(), *reflected_g = reflected_[1].data(), *reflected_b = reflected_[2].data();
  std::int32_t *y_plane = plane_[0].data(), *cb_plane = plane_[1].data(), *cr_plane = plane_[2].data();
  GaussianStream gaussian(rng, gaussian_);
  const int width = width_;
  for (int row = 0; row < height_; ++row) {
    const std::uint8_t* material = surfaces.material.ptr<std::uint8_t>(row);
    const float* shade = surfaces.shade.ptr<float>(row);
    const std::size_t first = static_cast<std::size_t>(row) * static_cast<std::size_t>(width);
    const float *vignetting_r = &vignetting_[0][first], *vignetting_g = &vignetting_[1][first],
                *vignetting_b = &vignetting_[2][first];
    gaussian.fill(noise, noise_.size());  // red, green, blue per pixel, in that order
    for (int col = 0; col < width; ++col) {
      const std::uint8_t m = material[col];
      reflected_r[col] = raw_r[m], reflected_g[col] = raw_g[m], reflected_b[col] = raw_b[m];
    }
    // Per pixel, branch-free so it vectorises: raw signal in electrons, shot noise (Poisson, as a Gaussian) plus
    // read noise, saturation at full well, white balance, color correction, clipping, gamma, YCbCr.
    for (int col = 0; col < width; ++col) {
      const float light_here = shade[col];
      const auto balance = [&](float raw, float vignetting, float noise_draw, float gain) {
        const float signal = raw * (light_here * vignetting) * electrons;
        const float noisy = signal + std::sqrt(signal + read_variance) * noise_draw;
        return clamp_unit(noisy / electrons) * gain;
      };
      const float r = balance(reflected_r[col], vignetting_r[col], noise[3 * col], gain_r);
      const float g = balance(reflected_g[col], vignetting_g[col], noise[3 * col + 1], gain_g);
      const float b = balance(reflected_b[col], vignetting_b[col], noise[3 * col + 2], gain_b);
      const float luminance = 0.2126f * r + 0.7152f * g + 0.0722f * b;
      const auto encoded = [&](float balanced) {
        const float corrected = clamp_unit(balanced + boost * (balanced - luminance));
        return encode[static_cast<int>(corrected * top_index + 0.5f)];
      };
      const float er = encoded(r), eg = encoded(g), eb = encoded(b);
      // color::rgb_to_ycc's BT.601 full-range matrix, in float for speed.
      const float y = 0.299f * er + 0.587f * eg + 0.114f * eb;
      const float cb = 128.5f - 0.168736f * er - 0.331264f * eg + 0.5f * eb;
      const float cr = 128.5f + 0.5f * er - 0.418688f * eg - 0.081312f * eb;
      y_plane[col] = static_cast<std::int32_t>(clamp_byte(y + 0.5f));
      cb_plane[col] = static_cast<std::int32_t>(clamp_byte(cb));
      cr_plane[col] = static_cast<std::int32_t>(clamp_byte(cr));
    }
    cv::Vec3b* pixel = out.ptr<cv::Vec3b>(row);
    for (int col = 0; col < width; ++col)
      pixel[col] = {static_cast<std::uint8_t>(y_plane[col]), static_cast<std::uint8_t>(cb_plane[col]),
                    static_cast<std::uint8_t>(cr_plane[col])};
  }
}

}  // namespace autocolor::sim
