#pragma once
// Learning a color at a pose, the fitting half: the colors learned so far, each a model the bootstrap test
// chose (core/color), and the color map rebuilt from all of them after every new color.

#include <array>
#include <cstddef>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/matx.hpp>

#include "core/color/color_map.hpp"
#include "core/color/color_model.hpp"
#include "core/color/label.hpp"

namespace autocolor::learning {

using color::FieldColor;

struct FitOptions {
  std::size_t max_samples = 4000;  // a larger sample is subsampled uniformly (the bootstrap's cost grows with it)
  // One pose sees a surface under one light geometry; from elsewhere it is lit more or less (shading scales
  // RGB, so in YCbCr it moves along the line from black (0, 128, 128) through the color). A learned model gets
  // this share of the color's distance from black as extra sd along that line, so the map generalises across
  // views: a Gaussian around its mean, a histogram around each of its bins (blur_histogram: else a view 15%
  // darker falls into empty bins and is not the color at all). 0.35 recalled more of a beacon's shaded side
  // (42% darker than its lit side under the challenge lights) but made learned maps lose poses in localization
  // (1.6-1.8x the labelled map's error in Table I): docs/results-table1.md, fifth session.
  double shading_sd_share = 0.25;
  // The camera's color processing is not linear (gamma, saturation), so other views also drift in chroma a
  // little off that line: this much extra sd (levels) in Cb and Cr.
  double view_chroma_sd = 5;
  color::ModelChoiceOptions model_choice;
  color::ColorMapOptions map;
};

// The covariance (levels², YCbCr) other views of a surface seen at `levels` add to its model.
Eigen::Matrix3d view_prior_covariance(const Eigen::Vector3d& levels, const FitOptions& options);

// Copyable value. The map's labels are the field colors (label_of(FieldColor), names kFieldColorNames).
class LearnedColors {
 public:
  explicit LearnedColors(const FitOptions& options = {});

  // Fits `color`'s model on the samples (>= 2) with the shading prior, replacing any earlier one, and rebuilds
  // the map.
  // Randomness (subsampling, bootstrap resamples) only from `rng`.
  const color::ModelChoice& learn(FieldColor color, std::span<const cv::Vec3b> samples, std::mt19937_64& rng);

  bool knows(FieldColor color) const { return choices_[color::label_of(color)].has_value(); }
  std::vector<FieldColor> known() const;
  const std::optional<color::ModelChoice>& choice(FieldColor color) const { return choices_[color::label_of(color)]; }
  // The samples `color`'s model was fitted on (subsampled as it was); empty while it is not known.
  std::span<const cv::Vec3b> fitted_samples(FieldColor color) const { return fitted_[color::label_of(color)]; }
  // The map of every color learned so far; nullptr before the first.
  const color::ColorMap* map() const { return map_ ? &*map_ : nullptr; }

 private:
  FitOptions options_;
  std::array<std::optional<color::ModelChoice>, color::kFieldColorCount> choices_;
  std::array<std::vector<cv::Vec3b>, color::kFieldColorCount> fitted_;
  std::optional<color::ColorMap> map_;
};

}  // namespace autocolor::learning
