#include "robot/sim/sensor.hpp"

#include <algorithm>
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
  for (std::size_t c = 0; c < 3; ++c) {
    signal_[c].resize(static_cast<std::size_t>(width_));
    noise_[c].resize(static_cast<std::size_t>(width_));
    level_[c].resize(static_cast<std::size_t>(width_));
  }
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
  material_raw_.resize(materials.size());
  for (std::size_t m = 0; m < materials.size(); ++m) material_raw_[m] = materials[m].reflectance.array() * per_reflectance;

  const float electrons = static_cast<float>(options_.full_well_electrons);
  const float read_variance = static_cast<float>(options_.read_noise_electrons * options_.read_noise_electrons);
  const float top_index = static_cast<float>(encode_.size() - 1);
  const float boost = static_cast<float>(options_.saturation_boost);
  const std::array<float, 3> white_balance{white_balance_gain_[0], white_balance_gain_[1], white_balance_gain_[2]};
  GaussianStream gaussian(rng, gaussian_);
  const auto width = static_cast<std::size_t>(width_);
  for (int row = 0; row < height_; ++row) {
    const std::uint8_t* material = surfaces.material.ptr<std::uint8_t>(row);
    const float* shade = surfaces.shade.ptr<float>(row);
    const std::size_t first = static_cast<std::size_t>(row) * width;
    // The raw signal in electrons, and the row's noise draws (red, green, blue per pixel, in that order).
    for (std::size_t col = 0; col < width; ++col) {
      const Eigen::Array3f& raw = material_raw_[material[col]];
      for (std::size_t c = 0; c < 3; ++c)
        signal_[c][col] = raw[static_cast<Eigen::Index>(c)] * (shade[col] * vignetting_[c][first + col]) * electrons;
    }
    for (std::size_t col = 0; col < width; ++col)
      for (std::size_t c = 0; c < 3; ++c) noise_[c][col] = gaussian.next();
    // Per pixel, branch-free so it vectorises: shot noise (Poisson, as a Gaussian) plus read noise in electrons,
    // saturation at full well, white balance, color correction, clipping, and the index into the gamma table.
    const float *signal_r = signal_[0].data(), *signal_g = signal_[1].data(), *signal_b = signal_[2].data();
    const float *noise_r = noise_[0].data(), *noise_g = noise_[1].data(), *noise_b = noise_[2].data();
    std::int32_t *level_r = level_[0].data(), *level_g = level_[1].data(), *level_b = level_[2].data();
    for (std::size_t col = 0; col < width; ++col) {
      const auto balance = [&](float signal, float noise, float gain) {
        const float noisy = signal + std::sqrt(signal + read_variance) * noise;
        return clamp_unit(noisy / electrons) * gain;
      };
      const float r = balance(signal_r[col], noise_r[col], white_balance[0]);
      const float g = balance(signal_g[col], noise_g[col], white_balance[1]);
      const float b = balance(signal_b[col], noise_b[col], white_balance[2]);
      const float luminance = 0.2126f * r + 0.7152f * g + 0.0722f * b;
      const auto level = [&](float balanced) {
        const float corrected = clamp_unit(balanced + boost * (balanced - luminance));
        return static_cast<std::int32_t>(corrected * top_index + 0.5f);
      };
      level_r[col] = level(r);
      level_g[col] = level(g);
      level_b[col] = level(b);
    }
    cv::Vec3b* pixel = out.ptr<cv::Vec3b>(row);
    for (std::size_t col = 0; col < width; ++col) {
      // color::rgb_to_ycc's BT.601 full-range matrix, in float for speed.
      const float r = encode_[static_cast<std::size_t>(level_r[col])], g = encode_[static_cast<std::size_t>(level_g[col])],
                  b = encode_[static_cast<std::size_t>(level_b[col])];
      const float y = 0.299f * r + 0.587f * g + 0.114f * b;
      const float cb = 128.5f - 0.168736f * r - 0.331264f * g + 0.5f * b;
      const float cr = 128.5f + 0.5f * r - 0.418688f * g - 0.081312f * b;
      pixel[col] = {static_cast<std::uint8_t>(std::clamp(y + 0.5f, 0.0f, 255.0f)),
                    static_cast<std::uint8_t>(std::clamp(cb, 0.0f, 255.0f)),
                    static_cast<std::uint8_t>(std::clamp(cr, 0.0f, 255.0f))};
    }
  }
}

}  // namespace autocolor::sim
