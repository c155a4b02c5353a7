#include "core/learning/internal/sample_spread.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/color/ycbcr.hpp"

namespace autocolor::learning::internal {

namespace {
double median_of(std::vector<double>& values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// 1.4826 · MAD estimates a normal sd; never below one level, so a flat synthetic patch keeps its neighbours.
constexpr double kMadToSd = 1.4826;
constexpr double kMinSd = 1.0;

// The median of `values` and 1.4826 · their MAD, at least `min_sd`; reorders `values`.
std::pair<double, double> median_and_sd(std::vector<double>& values, double min_sd = kMinSd) {
  const double median = median_of(values);
  for (double& value : values) value = std::abs(value - median);
  return {median, std::max(min_sd, kMadToSd * median_of(values))};
}

// Per YCbCr channel, the samples' median and robust sd.
void set_ycc_spread(std::span<const cv::Vec3b> samples, RobustSpread& spread) {
  std::vector<double> values(samples.size());
  for (int channel = 0; channel < 3; ++channel) {
    for (std::size_t i = 0; i < samples.size(); ++i) values[i] = samples[i][channel];
    std::tie(spread.median[channel], spread.sd[channel]) = median_and_sd(values);
  }
}

// The standard normal's quantile: Newton's method on its distribution function, from 0 (p in (0, 1)).
double standard_normal_quantile(double p) {
  assert(p > 0 && p < 1);
  double z = 0;
  for (int step = 0; step < 50; ++step) {
    const double cdf = 0.5 * std::erfc(-z / std::numbers::sqrt2);
    const double density = std::exp(-0.5 * z * z) / std::sqrt(2 * std::numbers::pi);
    const double next = std::clamp(z - (cdf - p) / density, z - 1.0, z + 1.0);
    if (std::abs(next - z) < 1e-10) return next;
    z = next;
  }
  return z;
}

// robust_spread's reach around a set's median (see the header), built once from the set.
class SurfaceReach {
 public:
  SurfaceReach(std::span<const cv::Vec3b> samples, const cv::Vec3d& median, double outlier_sds, double shading_share,
               double face_chroma_share, double min_across_reach = 0)
      : median_(median[0], median[1], median[2]) {
    const Eigen::Vector3d from_black = median_ - Eigen::Vector3d(0, 128, 128);
    line_ = from_black.norm() >= 1 ? Eigen::Vector3d(from_black.normalized()) : Eigen::Vector3d::UnitX();
    const std::size_t n = samples.size();
    std::vector<double> along(n);
    std::array<std::vector<double>, 3> across;
    for (auto& channel : across) channel.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto [offset_along, rest] = split(Eigen::Vector3d(samples[i][0], samples[i][1], samples[i][2]));
      along[i] = offset_along;
      for (std::size_t c = 0; c < 3; ++c) across[c][i] = rest[static_cast<Eigen::Index>(c)];
    }
    double along_sd = 0;
    std::tie(along_centre_, along_sd) = median_and_sd(along);
    along_reach_ = std::max(2 * outlier_sds * along_sd, shading_share * from_black.norm());
    const double chroma_reach = std::max(face_chroma_share * from_black.tail<2>().norm(), min_across_reach);
    for (std::size_t c = 0; c < 3; ++c) {
      const auto [centre, sd] = median_and_sd(across[c]);
      across_centre_[c] = centre;
      across_reach_[c] = std::max(outlier_sds * sd, chroma_reach);
    }
  }

  bool reaches(const Eigen::Vector3d& pixel) const {
    const auto [along, rest] = split(pixel);
    bool inside = std::abs(along - along_centre_) <= along_reach_;
    for (std::size_t c = 0; c < 3; ++c)
      inside = inside && std::abs(rest[static_cast<Eigen::Index>(c)] - across_centre_[c]) <= across_reach_[c];
    return inside;
  }

 private:
  // A pixel's offset from the median: its part along the shading line, and the rest.
  std::pair<double, Eigen::Vector3d> split(const Eigen::Vector3d& pixel) const {
    const Eigen::Vector3d offset = pixel - median_;
    const double along = offset.dot(line_);
    return {along, offset - along * line_};
  }

  Eigen::Vector3d median_, line_;
  double along_centre_ = 0, along_reach_ = 0;
  std::array<double, 3> across_centre_{}, across_reach_{};
};
}  // namespace

RobustSpread robust_spread(std::span<const cv::Vec3b> samples, double outlier_sds, double shading_share,
                           double face_chroma_share) {
  assert(!samples.empty());
  RobustSpread spread;
  set_ycc_spread(samples, spread);
  const SurfaceReach reach(samples, spread.median, outlier_sds, shading_share, face_chroma_share);
  spread.inliers.reserve(samples.size());
  for (const cv::Vec3b& sample : samples)
    if (reach.reaches(Eigen::Vector3d(sample[0], sample[1], sample[2]))) spread.inliers.push_back(sample);
  spread.outlier_share = 1.0 - static_cast<double>(spread.inliers.size()) / static_cast<double>(samples.size());
  return spread;
}

namespace {
// A set of samples seen in one view (or pooled from several), its median and agreeing_views' reach around it.
class ViewOfSurface {
 public:
  ViewOfSurface(std::span<const cv::Vec3b> samples, double outlier_sds, double shading_share, double face_chroma_share,
                double view_chroma_reach)
      : median_(median_of_set(samples)),
        reach_(samples, median_, outlier_sds, shading_share, face_chroma_share, view_chroma_reach) {}

  // Either within the other's reach: a view of one surface lit more brightly than another is the other lit less,
  // and the shading line of a clipped view points elsewhere (heldout-14's floodlit lines, Y 251, lie 28 levels
  // off the shading line of its poles in the fill in Cb; the poles lie 13 off the lines').
  bool same_surface_as(const ViewOfSurface& other) const {
    return reach_.reaches(as_vector(other.median_)) || other.reach_.reaches(as_vector(median_));
  }

 private:
  static cv::Vec3d median_of_set(std::span<const cv::Vec3b> samples) {
    RobustSpread spread;
    set_ycc_spread(samples, spread);
    return spread.median;
  }
  static Eigen::Vector3d as_vector(const cv::Vec3d& v) { return {v[0], v[1], v[2]}; }

  cv::Vec3d median_;
  SurfaceReach reach_;
};
}  // namespace

std::vector<std::size_t> agreeing_views(std::span<const std::vector<cv::Vec3b>> views, double outlier_sds,
                                        double shading_share, double face_chroma_share, double view_chroma_reach) {
  std::vector<cv::Vec3b> pooled;
  for (const std::vector<cv::Vec3b>& view : views) pooled.insert(pooled.end(), view.begin(), view.end());
  std::vector<std::size_t> kept;
  if (pooled.empty()) return kept;
  const ViewOfSurface pool(pooled, outlier_sds, shading_share, face_chroma_share, view_chroma_reach);
  for (std::size_t v = 0; v < views.size(); ++v)
    if (!views[v].empty() &&
        pool.same_surface_as(ViewOfSurface(views[v], outlier_sds, shading_share, face_chroma_share, view_chroma_reach)))
      kept.push_back(v);
  return kept;
}

bool could_be_one_surface(std::span<const cv::Vec3b> surface, std::span<const cv::Vec3b> view, double outlier_sds,
                          double shading_share, double face_chroma_share, double view_chroma_reach) {
  assert(!surface.empty() && !view.empty());
  return ViewOfSurface(surface, outlier_sds, shading_share, face_chroma_share, view_chroma_reach)
      .same_surface_as(ViewOfSurface(view, outlier_sds, shading_share, face_chroma_share, view_chroma_reach));
}

std::optional<RobustSpread> censored_spread(std::span<const cv::Vec3b> samples, double outlier_sds,
                                            const color::CameraResponseModel& camera, double min_censored_share) {
  assert(!samples.empty());
  const std::size_t n = samples.size();
  const double clip_code = color::CameraResponseModel::kClipMarginCodes;
  std::array<std::vector<double>, 3> linear;
  std::array<std::vector<bool>, 3> clipped;
  std::array<std::size_t, 3> clipped_count{};
  for (std::size_t c = 0; c < 3; ++c) {
    linear[c].resize(n);
    clipped[c].resize(n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const color::Rgb rgb = color::ycc_to_rgb({static_cast<double>(samples[i][0]), static_cast<double>(samples[i][1]),
                                              static_cast<double>(samples[i][2])});
    const std::array<double, 3> codes{rgb.r, rgb.g, rgb.b};
    for (std::size_t c = 0; c < 3; ++c) {
      linear[c][i] = camera.decode(static_cast<float>(codes[c]));
      clipped[c][i] = codes[c] <= clip_code;
      clipped_count[c] += clipped[c][i];
    }
  }
  const auto censored = [&](std::size_t c) {
    return static_cast<double>(clipped_count[c]) >= min_censored_share * static_cast<double>(n);
  };
  if (!censored(0) && !censored(1) && !censored(2)) return std::nullopt;

  // Per channel the reach [low, high] of an inlier's linear signal; a channel too clipped to measure keeps only
  // its clipped samples.
  constexpr std::size_t kMinAboveClip = 10;
  std::array<double, 3> low{}, high{};
  std::array<bool, 3> clipped_only{};
  const double clip_level = camera.decode(static_cast<float>(clip_code));
  for (std::size_t c = 0; c < 3; ++c) {
    if (!censored(c)) {
      std::vector<double> values = linear[c];
      // One code step at black, so a flat channel keeps its neighbours.
      const auto [median, sd] = median_and_sd(values, camera.decode(1.0f) - camera.decode(0.0f));
      low[c] = median - outlier_sds * sd;
      high[c] = median + outlier_sds * sd;
      continue;
    }
    std::vector<double> above;
    for (std::size_t i = 0; i < n; ++i)
      if (!clipped[c][i]) above.push_back(linear[c][i]);
    if (above.size() < kMinAboveClip) {
      clipped_only[c] = true;
      continue;
    }
    // P(x <= clip) = p and the median of the samples above it is the (1 + p) / 2 quantile.
    const double p = static_cast<double>(clipped_count[c]) / static_cast<double>(n);
    const double z_clip = standard_normal_quantile(p), z_above = standard_normal_quantile(0.5 * (1 + p));
    const double sd = std::max(0.0, median_of(above) - clip_level) / (z_above - z_clip);
    const double mean = clip_level - sd * z_clip;
    low[c] = mean - outlier_sds * sd;
    high[c] = mean + outlier_sds * sd;
  }

  RobustSpread spread;
  set_ycc_spread(samples, spread);
  spread.inliers.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    bool inlier = true;
    for (std::size_t c = 0; c < 3 && inlier; ++c)
      inlier = clipped_only[c] ? clipped[c][i] : (clipped[c][i] || linear[c][i] >= low[c]) && linear[c][i] <= high[c];
    if (inlier) spread.inliers.push_back(samples[i]);
  }
  spread.outlier_share = 1.0 - static_cast<double>(spread.inliers.size()) / static_cast<double>(n);
  return spread;
}

}  // namespace autocolor::learning::internal
