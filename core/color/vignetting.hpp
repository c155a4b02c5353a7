#pragma once
// The lens's radial falloff (vignetting): per channel, the light a pixel receives falls with its squared
// distance r² from the image centre (r² = 1 at the corners), differently per channel, so corners come out darker
// and tinted (the ERS-7's are bluish). A color model is the same at every pixel, so the robot estimates the
// falloff from one uniform surface it knows it sees (its start scan's carpet) and corrects every frame.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "core/color/camera_response.hpp"
#include "core/color/ycbcr.hpp"

namespace autocolor::color {

// Gain relative to the centre: 1 - (1 - corner_gain) r², per red, green, blue linear signal.
struct Vignetting {
  Eigen::Array3d corner_gain = Eigen::Array3d::Ones();

  double gain(int channel, double radius2) const { return 1.0 - (1.0 - corner_gain[channel]) * radius2; }
};

// Squared distance of pixel (col, row)'s centre from the image centre, 1 at the corners.
double normalized_radius2(const cv::Size& size, int col, int row);

struct VignettingEstimateOptions {
  int radius_bins = 8;                   // rings of equal width in r²
  int min_bins = 4;                      // usable rings needed for a fit
  double min_radius2_span = 0.5;         // between the innermost and outermost usable ring
  // A lens darkens; an estimate outside this range is refused as the surface not being uniform.
  double min_corner_gain = 0.1, max_corner_gain = 1.2;

  std::string validation_error() const;  // empty when valid
};

// One uniform surface as the frames show it: the pixels its masks mark (255), mask f over frame f.
struct UniformSurface {
  std::string name;  // in the estimate's message, for the channels it measured
  std::span<const YccImage> frames;
  std::span<const cv::Mat1b> masks;
  std::size_t min_pixels_per_ring = 200;  // a ring with fewer of the surface's pixels is not used
};

struct VignettingEstimate {
  bool ok = false;
  Vignetting vignetting;  // identity unless ok
  std::string message;    // what the fit found, or why there is none
  std::size_t pixels = 0;              // of the surfaces, in rings with enough of them
  std::array<int, 3> rings_used{};     // per channel: rings whose median that channel did not clip, on the surface
                                       // that measured it (else on the first surface)
  // Per channel: the index of the surface it was fitted on, or -1 when green's gain was taken.
  std::array<int, 3> measured_on{-1, -1, -1};

  bool measured(int channel) const { return measured_on[static_cast<std::size_t>(channel)] >= 0; }
};

// Fits each channel's linear signal over a surface's pixels, ring by ring: a ring's median code per channel
// (robust to shadows and things standing on the surface, and to clipping while less than half the ring is
// clipped), taken back through the camera's response, then a weighted least-squares line in r². A ring whose
// median a channel clips is left out of that channel. Each channel is fitted on the first of `surfaces` that
// spans enough rings of it (a green carpet's red is clipped at 0, the white lines' is not); a channel no surface
// measures takes green's gain (the lens's falloff is mostly common to all channels), and without green there is
// no estimate. Each surface's frames and masks must pair up, all of one size (std::invalid_argument otherwise).
VignettingEstimate estimate_vignetting(std::span<const UniformSurface> surfaces, const CameraResponseModel& camera,
                                       const VignettingEstimateOptions& options = {});
// The same over one surface.
VignettingEstimate estimate_vignetting(std::span<const YccImage> frames, std::span<const cv::Mat1b> masks,
                                       const CameraResponseModel& camera, const VignettingEstimateOptions& options = {});

// Undoes a vignetting frame by frame, for one image size: per pixel, back to linear signals, divided by the
// gain there, and through the camera's response again. A channel the camera clipped stays clipped: it carries
// only a bound, and dividing that by a corner's gain would invent color (a blue goal's red clipped at 0).
class VignettingCorrection {
 public:
  VignettingCorrection(const Vignetting& vignetting, const CameraResponseModel& camera, const cv::Size& size);

  // `out` gets the corrected `in` (same size as the correction's, else std::invalid_argument); allocates nothing
  // once `out` has that size. `in` and `out` may be the same image.
  void apply(const YccImage& in, YccImage& out) const;

 private:
  CameraResponseModel camera_;
  cv::Size size_;
  std::vector<Eigen::Array3f> inverse_gain_;  // per pixel, row-major
};

}  // namespace autocolor::color
