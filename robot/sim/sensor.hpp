#pragma once
// The ERS-7's image formation: light on each surface → raw sensor signal with shot and read noise → fixed
// white balance and gain (calibrated once, never adapted) → color correction → clipping → sRGB gamma → YCbCr.

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "core/color/ycbcr.hpp"
#include "core/world/camera.hpp"
#include "robot/scenario/lighting_schedule.hpp"
#include "robot/sim/renderer.hpp"

namespace autocolor::sim {

struct SensorOptions {
  // The light the camera's white balance and gain were calibrated under, once.
  scenario::Lighting calibration{1000, 3500};
  // Raw signal (1 = saturation) of a reflectance-1 horizontal surface's green under the calibration light.
  double raw_white = 0.42;
  // Linear output (1 = the top code) a reflectance-1 horizontal surface gets under the calibration light.
  double output_white = 0.92;
  // Relative sensitivity of the raw red, green and blue pixels (small CMOS pixels see little blue).
  Eigen::Vector3d channel_sensitivity{0.75, 1.0, 0.70};
  double full_well_electrons = 20000;  // electrons at raw saturation: sets the shot noise
  double read_noise_electrons = 12;
  // The color-correction matrix every small-sensor camera applies after white balance, modelled as a saturation
  // boost in linear RGB: rgb + boost (rgb - luminance). It also amplifies chroma noise more than luma noise.
  double saturation_boost = 0.6;
  // Per-channel gain at the image corners (radial, r^2 falloff from 1 at the centre): darker, bluish corners.
  Eigen::Vector3d corner_gain{0.30, 0.42, 0.72};
};

class CameraSensor {
 public:
  CameraSensor(const world::CameraIntrinsics& intrinsics, const SensorOptions& options = {});

  // Exposes one frame: `out` gets Y, Cb, Cr. Noise draws come from `rng` only. Allocates nothing once `out` has
  // the image's size and `materials` has been seen before.
  void expose(const SurfaceImage& surfaces, const std::vector<Material>& materials, const scenario::Lighting& lighting,
              std::mt19937_64& rng, color::YccImage& out);

  const SensorOptions& options() const { return options_; }

 private:
  SensorOptions options_;
  int width_, height_;
  Eigen::Array3f white_balance_gain_;     // per channel, from raw to linear output
  float exposure_;                        // raw signal per lux of a reflectance-1 surface with unit sensitivity
  std::array<std::vector<float>, 3> vignetting_;  // per channel, per pixel (row-major)
  std::array<std::array<float, 256>, 3> material_raw_{};  // per channel, per material index, this frame
  std::array<float, 4096> encode_;                         // linear output → sRGB-encoded level 0..255
  std::array<float, 4096> gaussian_;                       // standard normal quantiles, drawn by 12-bit index
  // One row's working buffers: noise draws (red, green, blue per pixel), raw signal per unit light (per channel)
  // and the Y, Cb, Cr planes.
  std::vector<float> noise_;
  std::array<std::vector<float>, 3> reflected_;
  std::array<std::vector<std::int32_t>, 3> plane_;  // int32, not bytes: byte stores could alias the inputs
};

}  // namespace autocolor::sim
