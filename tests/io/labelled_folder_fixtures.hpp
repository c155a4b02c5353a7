#pragma once
// A small synthetic labelled folder: three colors drawn from known Gaussians, a quarter of the pixels unlabelled.

#include <random>

#include "io/labelled_folder.hpp"
#include "tests/support/color_samples.hpp"

namespace autocolor::io::testing {

// Color l has mean (100 + step * l, 120, 140) and isotropic sigma; unlabelled pixels are far from all three.
inline LabelledFolder three_color_folder(double step, double sigma, int images, std::uint64_t seed,
                                         Colorspace colorspace = Colorspace::YCbCr) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> pick(0, 3);
  std::normal_distribution<double> noise(0, sigma);
  LabelledFolder folder;
  folder.colorspace = colorspace;
  folder.label_names = {"green", "white", "orange"};
  for (int i = 0; i < images; ++i) {
    color::LabelledFrame frame{color::YccImage(40, 52), color::LabelImage(40, 52)};
    for (int r = 0; r < frame.image.rows; ++r)
      for (int c = 0; c < frame.image.cols; ++c) {
        const int l = pick(rng);
        frame.labels(r, c) = l == 3 ? color::kUnknownLabel : static_cast<color::Label>(l);
        const Eigen::Vector3d mean(100 + step * (l == 3 ? 5 : l), 120, 140);
        frame.image(r, c) =
            autocolor::testing::to_pixel(mean + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
      }
    folder.image_names.push_back("frame" + std::to_string(i));
    folder.frames.push_back(std::move(frame));
  }
  return folder;
}

}  // namespace autocolor::io::testing
