#include "core/color/vignetting.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <stdexcept>

namespace autocolor::color {
namespace {

// One ring's pixels: a histogram of each channel's RGB code, and their r².
struct Ring {
  std::array<std::array<std::size_t, 256>, 3> codes{};
  std::size_t pixels = 0;
  double radius2_sum = 0;

  double median_code(int channel) const {
    const std::size_t half = (pixels + 1) / 2;
    std::size_t seen = 0;
    for (std::size_t code = 0; code < 256; ++code) {
      seen += codes[static_cast<std::size_t>(channel)][code];
      if (seen >= half) return static_cast<double>(code);
    }
    return 255;
  }
};

constexpr std::array<const char*, 3> kChannelNames{"red", "green", "blue"};

// One channel's usable rings.
struct ChannelRings {
  std::vector<double> radius2, weight, signal;

  bool spans(const VignettingEstimateOptions& options) const {
    return static_cast<int>(radius2.size()) >= options.min_bins &&
           radius2.back() - radius2.front() >= options.min_radius2_span;
  }
  // Weighted least squares of signal = a + b r², by its 2×2 normal equations; the corner's gain is (a + b) / a.
  double corner_gain() const {
    double w = 0, wx = 0, wxx = 0, ws = 0, wxs = 0;
    for (std::size_t i = 0; i < radius2.size(); ++i) {
      w += weight[i];
      wx += weight[i] * radius2[i];
      wxx += weight[i] * radius2[i] * radius2[i];
      ws += weight[i] * signal[i];
      wxs += weight[i] * radius2[i] * signal[i];
    }
    const double determinant = w * wxx - wx * wx;  // > 0: the rings span a range of r²
    const double centre = (wxx * ws - wx * wxs) / determinant, slope = (w * wxs - wx * ws) / determinant;
    return centre > 0 ? (centre + slope) / centre : 0.0;
  }
};

// One surface's fit: per channel its corner gain when its rings span enough, and how many rings it had.
struct SurfaceFit {
  std::array<std::optional<double>, 3> gain;
  std::array<int, 3> rings{};
  std::size_t pixels = 0;  // in rings with enough of the surface
};

SurfaceFit fit_surface(const UniformSurface& surface, const cv::Size& size, const CameraResponseModel& camera,
                       const VignettingEstimateOptions& options) {
  if (surface.frames.size() != surface.masks.size())
    throw std::invalid_argument("estimate_vignetting: surface '" + surface.name + "' needs one mask per frame");
  std::vector<Ring> rings(static_cast<std::size_t>(options.radius_bins));
  for (std::size_t f = 0; f < surface.frames.size(); ++f) {
    const YccImage& frame = surface.frames[f];
    if (surface.masks[f].size() != frame.size() || frame.size() != size)
      throw std::invalid_argument("estimate_vignetting: frames and masks must share one size");
    for (int row = 0; row < frame.rows; ++row)
      for (int col = 0; col < frame.cols; ++col) {
        if (surface.masks[f](row, col) == 0) continue;
        const double radius2 = normalized_radius2(frame.size(), col, row);
        const auto bin = std::min(static_cast<std::size_t>(radius2 * options.radius_bins), rings.size() - 1);
        const cv::Vec3b& p = frame(row, col);
        const Rgb rgb = ycc_to_rgb({static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2])});
        Ring& ring = rings[bin];
        ++ring.codes[0][clamp_to_byte(rgb.r)];
        ++ring.codes[1][clamp_to_byte(rgb.g)];
        ++ring.codes[2][clamp_to_byte(rgb.b)];
        ++ring.pixels;
        ring.radius2_sum += radius2;
      }
  }

  // Per channel, its usable rings: mean r², pixel count (the weight) and the ring median's linear signal. A ring
  // whose median is clipped in a channel tells nothing of that channel (a green carpet's red is at 0 after the
  // boost), but still of the others.
  std::array<ChannelRings, 3> channels;
  SurfaceFit fit;
  for (const Ring& ring : rings) {
    if (ring.pixels < surface.min_pixels_per_ring) continue;
    const LinearSignal median = camera.to_linear(Rgb{ring.median_code(0), ring.median_code(1), ring.median_code(2)});
    fit.pixels += ring.pixels;
    for (std::size_t c = 0; c < 3; ++c) {
      if (median.clipped_low[c] || median.clipped_high[c]) continue;
      channels[c].radius2.push_back(ring.radius2_sum / static_cast<double>(ring.pixels));
      channels[c].weight.push_back(static_cast<double>(ring.pixels));
      channels[c].signal.push_back(median.rgb[static_cast<Eigen::Index>(c)]);
    }
  }
  for (std::size_t c = 0; c < 3; ++c) {
    fit.rings[c] = static_cast<int>(channels[c].radius2.size());
    if (channels[c].spans(options)) fit.gain[c] = channels[c].corner_gain();
  }
  return fit;
}

std::string describe(const Vignetting& vignetting, const VignettingEstimate& estimate,
                     std::span<const UniformSurface> surfaces) {
  char text[200];
  std::snprintf(text, sizeof text, "corner gain r %.3f, g %.3f, b %.3f from %zu pixels (rings used %d, %d, %d)",
                vignetting.corner_gain[0], vignetting.corner_gain[1], vignetting.corner_gain[2], estimate.pixels,
                estimate.rings_used[0], estimate.rings_used[1], estimate.rings_used[2]);
  std::string described = text, measured, unmeasured;
  for (std::size_t c = 0; c < 3; ++c) {
    std::string& list = estimate.measured_on[c] < 0 ? unmeasured : measured;
    list += std::string(list.empty() ? "" : ", ") + kChannelNames[c];
    if (estimate.measured_on[c] >= 0) list += " on " + surfaces[static_cast<std::size_t>(estimate.measured_on[c])].name;
  }
  if (surfaces.size() > 1 && !measured.empty()) described += "; " + measured;
  if (!unmeasured.empty()) described += "; " + unmeasured + " clipped on every surface, green's gain taken";
  return described;
}

}  // namespace

double normalized_radius2(const cv::Size& size, int col, int row) {
  const double cx = 0.5 * size.width, cy = 0.5 * size.height;
  const double du = col + 0.5 - cx, dv = row + 0.5 - cy;
  return (du * du + dv * dv) / (cx * cx + cy * cy);
}

std::string VignettingEstimateOptions::validation_error() const {
  if (radius_bins < 2) return "radius_bins must be >= 2";
  if (min_bins < 2 || min_bins > radius_bins) return "min_bins must lie in [2, radius_bins]";
  if (!(min_radius2_span >= 0 && min_radius2_span <= 1)) return "min_radius2_span must lie in [0, 1]";
  if (!(min_corner_gain > 0 && min_corner_gain < max_corner_gain)) return "need 0 < min_corner_gain < max_corner_gain";
  return {};
}

VignettingEstimate estimate_vignetting(std::span<const UniformSurface> surfaces, const CameraResponseModel& camera,
                                       const VignettingEstimateOptions& options) {
  if (const std::string error = options.validation_error(); !error.empty())
    throw std::invalid_argument("VignettingEstimateOptions: " + error);
  if (surfaces.empty()) throw std::invalid_argument("estimate_vignetting: no surface given");
  std::optional<cv::Size> size;
  for (const UniformSurface& surface : surfaces)
    if (!surface.frames.empty() && !size) size = surface.frames.front().size();
  std::vector<SurfaceFit> fits;
  for (const UniformSurface& surface : surfaces)
    fits.push_back(fit_surface(surface, size.value_or(cv::Size()), camera, options));

  VignettingEstimate estimate;
  for (const SurfaceFit& fit : fits) estimate.pixels += fit.pixels;
  for (std::size_t c = 0; c < 3; ++c) {
    for (std::size_t s = 0; s < fits.size() && estimate.measured_on[c] < 0; ++s)
      if (fits[s].gain[c]) estimate.measured_on[c] = static_cast<int>(s);
    estimate.rings_used[c] = fits[static_cast<std::size_t>(std::max(estimate.measured_on[c], 0))].rings[c];
  }
  if (!estimate.measured(1)) {
    char text[160];
    std::snprintf(text, sizeof text, "too little of the surface across the image: green in %d usable rings, need %d "
                  "spanning r² %.2f", estimate.rings_used[1], options.min_bins, options.min_radius2_span);
    estimate.message = text;
    return estimate;
  }
  const double green = *fits[static_cast<std::size_t>(estimate.measured_on[1])].gain[1];
  Vignetting fitted;
  for (std::size_t c = 0; c < 3; ++c)
    fitted.corner_gain[static_cast<Eigen::Index>(c)] =
        estimate.measured(static_cast<int>(c)) ? *fits[static_cast<std::size_t>(estimate.measured_on[c])].gain[c] : green;
  estimate.message = describe(fitted, estimate, surfaces);
  if ((fitted.corner_gain < options.min_corner_gain).any() || (fitted.corner_gain > options.max_corner_gain).any()) {
    estimate.message = "refused, not a lens's falloff (the surface is not uniform?): " + estimate.message;
    return estimate;
  }
  estimate.ok = true;
  estimate.vignetting = fitted;
  return estimate;
}

VignettingEstimate estimate_vignetting(std::span<const YccImage> frames, std::span<const cv::Mat1b> masks,
                                       const CameraResponseModel& camera, const VignettingEstimateOptions& options) {
  const UniformSurface surface{"surface", frames, masks};
  return estimate_vignetting(std::span(&surface, 1), camera, options);
}

VignettingCorrection::VignettingCorrection(const Vignetting& vignetting, const CameraResponseModel& camera,
                                           const cv::Size& size)
    : camera_(camera), size_(size) {
  if (size.width < 1 || size.height < 1) throw std::invalid_argument("VignettingCorrection: empty image size");
  if (!((vignetting.corner_gain > 0).all())) throw std::invalid_argument("VignettingCorrection: corner gains must be > 0");
  inverse_gain_.resize(static_cast<std::size_t>(size.area()));
  for (int row = 0; row < size.height; ++row)
    for (int col = 0; col < size.width; ++col) {
      const double radius2 = normalized_radius2(size, col, row);
      Eigen::Array3f& inverse = inverse_gain_[static_cast<std::size_t>(row * size.width + col)];
      for (int c = 0; c < 3; ++c) inverse[c] = static_cast<float>(1.0 / vignetting.gain(c, radius2));
    }
}

void VignettingCorrection::apply(const YccImage& in, YccImage& out) const {
  if (in.size() != size_) throw std::invalid_argument("VignettingCorrection: the frame's size is not the correction's");
  out.create(size_);
  const float boost = camera_.boost(), low = CameraResponseModel::kClipMarginCodes, high = 255.0f - low;
  for (int row = 0; row < size_.height; ++row) {
    const cv::Vec3b* source = in.ptr<cv::Vec3b>(row);
    cv::Vec3b* target = out.ptr<cv::Vec3b>(row);
    const Eigen::Array3f* inverse = &inverse_gain_[static_cast<std::size_t>(row * size_.width)];
    for (int col = 0; col < size_.width; ++col) {
      // color::ycc_to_rgb in float, then each code back through the sRGB curve and the boost.
      const float y = source[col][0], cb = source[col][1] - 128.0f, cr = source[col][2] - 128.0f;
      const float code[3] = {y + 1.402f * cr, y - 0.344136f * cb - 0.714136f * cr, y + 1.772f * cb};
      float linear[3];
      for (int c = 0; c < 3; ++c) linear[c] = camera_.decode(code[c]);
      const float light = luminance(linear[0], linear[1], linear[2]);
      // A clipped channel's value is only a bound: it is not divided, and it is delivered clipped again.
      for (int c = 0; c < 3; ++c) {
        const bool clipped = code[c] <= low || code[c] >= high;
        linear[c] = (linear[c] + boost * light) / (1.0f + boost) * (clipped ? 1.0f : inverse[col][c]);
      }
      const float corrected_light = luminance(linear[0], linear[1], linear[2]);
      float encoded[3];
      for (int c = 0; c < 3; ++c) {
        const float boosted = code[c] <= low ? 0.0f : code[c] >= high ? 1.0f : linear[c] + boost * (linear[c] - corrected_light);
        encoded[c] = camera_.encode(boosted);
      }
      // color::rgb_to_ycc in float.
      const float r = encoded[0], g = encoded[1], b = encoded[2];
      const auto to_byte = [](float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 255.0f) + 0.5f); };
      target[col] = {to_byte(0.299f * r + 0.587f * g + 0.114f * b),
                     to_byte(128.0f - 0.168736f * r - 0.331264f * g + 0.5f * b),
                     to_byte(128.0f + 0.5f * r - 0.418688f * g - 0.081312f * b)};
    }
  }
}

}  // namespace autocolor::color
