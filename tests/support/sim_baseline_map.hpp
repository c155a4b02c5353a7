#pragma once
// The paper's hand-labelled baseline map, built the way docs/localization.md builds it with the CLI
// (`autocolor sim dataset` then `autocolor colormap train`): ground-truth labels of simulated frames at random
// poses under the scenario's light at time 0, with the dataset command's pose and head distributions.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/color/label.hpp"
#include "core/color/training.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/random_views.hpp"

namespace autocolor::test {

// Fewer samples and resamples than the CLI's defaults keep tests fast; the map is still a fit to the truth.
inline color::TrainingOptions fast_training_options() {
  color::TrainingOptions options;
  options.samples_per_label = 3000;
  options.model_choice.resamples = 12;
  return options;
}

inline color::ColorMap train_baseline_map(const scenario::Scenario& scenario, int frames = 30, std::uint64_t seed = 1,
                                          const color::TrainingOptions& options = fast_training_options()) {
  std::mt19937_64 rng(seed);
  const std::vector<std::string> names(color::kFieldColorNames.begin(), color::kFieldColorNames.end());
  return color::train_color_map(sim::render_labelled_frames(scenario, scenario.lighting.at(0.0), frames, seed), names, options,
                                rng)
      .map;
}

}  // namespace autocolor::test
