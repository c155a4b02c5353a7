#pragma once
// The paper's hand-labelled baseline map, built the way docs/localization.md builds it with the CLI
// (`autocolor sim dataset` then `autocolor colormap train`): ground-truth labels of simulated frames at random
// poses under the scenario's light at time 0, with the dataset command's pose and head distributions.

#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/color/label.hpp"
#include "core/color/training.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/frame_simulator.hpp"

namespace autocolor::test {

// Fewer samples and resamples than the CLI's defaults keep tests fast; the map is still a fit to the truth.
inline color::TrainingOptions fast_training_options() {
  color::TrainingOptions options;
  options.samples_per_label = 3000;
  options.model_choice.resamples = 12;
  return options;
}

inline std::vector<color::LabelledFrame> simulated_labelled_frames(const scenario::Scenario& scenario, int count,
                                                                   std::uint64_t seed) {
  sim::FrameSimulator simulator(scenario);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(-0.5 * scenario.field.play_length_mm, 0.5 * scenario.field.play_length_mm);
  std::uniform_real_distribution<double> y(-0.5 * scenario.field.play_width_mm, 0.5 * scenario.field.play_width_mm);
  std::uniform_real_distribution<double> heading(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> pan(world::deg_to_rad(-75), world::deg_to_rad(75));
  std::uniform_real_distribution<double> tilt(world::deg_to_rad(-35), world::deg_to_rad(5));
  const scenario::Lighting lighting = scenario.lighting.at(0.0);
  std::vector<color::LabelledFrame> frames;
  sim::SimulatedFrame frame;
  for (int i = 0; i < count; ++i) {
    const world::Pose2D body{x(rng), y(rng), heading(rng)};
    const world::HeadAngles head{pan(rng), tilt(rng)};
    simulator.render(world::camera_pose(body, head), lighting, rng, frame);
    frames.push_back({frame.image.clone(), frame.labels.clone()});
  }
  return frames;
}

inline color::ColorMap train_baseline_map(const scenario::Scenario& scenario, int frames = 30, std::uint64_t seed = 1,
                                          const color::TrainingOptions& options = fast_training_options()) {
  std::mt19937_64 rng(seed);
  const std::vector<std::string> names(color::kFieldColorNames.begin(), color::kFieldColorNames.end());
  return color::train_color_map(simulated_labelled_frames(scenario, frames, seed), names, options, rng).map;
}

}  // namespace autocolor::test
