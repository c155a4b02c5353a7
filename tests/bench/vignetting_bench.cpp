// The camera's vignetting correction, applied to every frame before anything looks at it (agent::
// VignettingCorrectedRobot), beside its baseline: the same correction with the sRGB curve computed per pixel
// (std::pow), which the correction's tables replace.
#include <algorithm>
#include <cmath>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include "core/color/vignetting.hpp"

namespace {

using namespace autocolor::color;

const Vignetting kErs7Lens{Eigen::Array3d(0.30, 0.42, 0.72)};
const cv::Size kSize(208, 160);

YccImage noisy_frame() {
  YccImage frame(kSize);
  cv::theRNG().state = 1;
  cv::randu(frame, cv::Scalar(40, 90, 90), cv::Scalar(220, 170, 170));
  return frame;
}

void BM_VignettingCorrection(benchmark::State& state) {
  const YccImage frame = noisy_frame();
  const VignettingCorrection correction(kErs7Lens, CameraResponseModel({}), kSize);
  YccImage out;
  for (auto _ : state) {
    correction.apply(frame, out);
    benchmark::DoNotOptimize(out.data);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(frame.total()));
}
BENCHMARK(BM_VignettingCorrection);

double decode(double code) {
  const double v = std::clamp(code, 0.0, 255.0) / 255.0;
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}
double encode(double linear) {
  const double v = std::clamp(linear, 0.0, 1.0);
  return 255.0 * (v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055);
}

void BM_VignettingCorrectionBaselinePerPixelPow(benchmark::State& state) {
  const YccImage frame = noisy_frame();
  YccImage out(kSize);
  constexpr double boost = 0.6;
  for (auto _ : state) {
    for (int row = 0; row < kSize.height; ++row)
      for (int col = 0; col < kSize.width; ++col) {
        const cv::Vec3b p = frame(row, col);
        const Rgb rgb = ycc_to_rgb({double(p[0]), double(p[1]), double(p[2])});
        Eigen::Array3d c(decode(rgb.r), decode(rgb.g), decode(rgb.b));
        const double light = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
        c = (c + boost * light) / (1 + boost);
        const double radius2 = normalized_radius2(kSize, col, row);
        for (int k = 0; k < 3; ++k) c[k] /= kErs7Lens.gain(k, radius2);
        const double corrected_light = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
        c += boost * (c - corrected_light);
        const Ycc ycc = rgb_to_ycc({encode(c[0]), encode(c[1]), encode(c[2])});
        out(row, col) = {clamp_to_byte(ycc.y), clamp_to_byte(ycc.cb), clamp_to_byte(ycc.cr)};
      }
    benchmark::DoNotOptimize(out.data);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(frame.total()));
}
BENCHMARK(BM_VignettingCorrectionBaselinePerPixelPow);

}  // namespace
