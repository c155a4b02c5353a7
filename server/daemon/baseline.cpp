#include "server/daemon/baseline.hpp"

#include <algorithm>
#include <random>
#include <thread>

#include "core/color/label.hpp"
#include "core/illumination/rg_histogram.hpp"

namespace autocolor::daemon {

LearnedIllumination learn_from_labelled_frames(std::span<const color::LabelledFrame> frames, std::uint64_t seed,
                                               const std::function<void(double)>& progress) {
  std::vector<illumination::RgPdf> histograms;
  histograms.reserve(frames.size());
  for (const auto& frame : frames) histograms.push_back(illumination::rg_histogram(frame.image).pdf());
  if (progress) progress(0.1);

  std::mt19937_64 rng(seed);
  color::TrainingOptions options;
  // The loop keeps one core; the map's table is built on the other.
  options.map.threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()) - 1, 1, 4);
  std::vector<std::string> names(color::kFieldColorNames.begin(), color::kFieldColorNames.end());
  color::TrainingResult trained = color::train_color_map(frames, std::move(names), options, rng);
  if (progress) progress(1.0);
  return {std::make_shared<const color::ColorMap>(std::move(trained.map)),
          std::make_shared<const illumination::IlluminationModel>(std::move(histograms))};
}

}  // namespace autocolor::daemon
