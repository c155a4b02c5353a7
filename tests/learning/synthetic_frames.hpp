#pragma once
// Frames for learning tests without the simulator: the test scene's ground-truth labels (tests/support, an
// independent ray caster) painted with one nominal YCbCr color per field color plus seeded noise.

#include <array>
#include <random>

#include <opencv2/core/mat.hpp>

#include "core/color/color_map.hpp"
#include "core/color/gaussian_model.hpp"
#include "core/color/label.hpp"
#include "tests/support/label_scene.hpp"

namespace autocolor::learning::test {

using color::FieldColor;

// Nominal YCbCr of each field color (green, white, orange, pink, yellow, blue, red, dark blue) and of
// unlabelled background, far enough apart that one noisy pixel is never taken for another color.
inline constexpr std::array<std::array<int, 3>, color::kFieldColorCount> kNominalYcc = {{
    {90, 110, 108}, {205, 128, 128}, {125, 80, 190}, {160, 132, 170},
    {175, 55, 150}, {80, 175, 100}, {90, 110, 200}, {40, 160, 110}}};
inline constexpr std::array<int, 3> kBackgroundYcc = {115, 122, 140};
inline constexpr double kNoiseSd = 3.0;

inline color::YccImage paint_labels(const color::LabelImage& labels, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0, kNoiseSd);
  color::YccImage frame(labels.size());
  for (int v = 0; v < labels.rows; ++v)
    for (int u = 0; u < labels.cols; ++u) {
      const std::array<int, 3>& nominal = labels(v, u) == color::kUnknownLabel ? kBackgroundYcc : kNominalYcc[labels(v, u)];
      for (int c = 0; c < 3; ++c) frame(v, u)[c] = color::clamp_to_byte(nominal[c] + noise(rng));
    }
  return frame;
}

// A map that knows `colors`, each as a Gaussian on its nominal color with the frames' noise.
inline color::ColorMap map_knowing(std::initializer_list<FieldColor> colors) {
  std::vector<color::LabelledModel> models;
  for (FieldColor c : colors) {
    color::GaussianModel model;
    const auto& nominal = kNominalYcc[color::label_of(c)];
    model.mean = {double(nominal[0]), double(nominal[1]), double(nominal[2])};
    model.covariance = Eigen::Matrix3d::Identity() * (kNoiseSd * kNoiseSd + color::kQuantisationVariance);
    model.sample_count = 1000;
    models.push_back({color::label_of(c), model});
  }
  return color::ColorMap::build({color::kFieldColorNames.begin(), color::kFieldColorNames.end()}, std::move(models),
                                color::ColorMapOptions{});
}

// Share of the mask's pixels whose ground truth is `color` (1 for an empty mask).
inline double purity(const cv::Mat1b& mask, const color::LabelImage& truth, FieldColor color) {
  int taken = 0, right = 0;
  for (int v = 0; v < mask.rows; ++v)
    for (int u = 0; u < mask.cols; ++u)
      if (mask(v, u)) {
        ++taken;
        right += truth(v, u) == color::label_of(color);
      }
  return taken == 0 ? 1.0 : static_cast<double>(right) / taken;
}

}  // namespace autocolor::learning::test
