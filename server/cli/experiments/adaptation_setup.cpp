#include "server/cli/experiments/adaptation_setup.hpp"

#include <cstdio>
#include <numbers>
#include <random>

#include "core/color/label.hpp"
#include "core/illumination/rg_histogram.hpp"
#include "robot/sim/frame_simulator.hpp"

namespace autocolor::experiments {

std::vector<color::LabelledFrame> random_labelled_frames(const scenario::Scenario& scenario,
                                                         const scenario::Lighting& lighting, int count,
                                                         std::uint64_t seed) {
  sim::FrameSimulator simulator(scenario);
  std::mt19937_64 rng(seed);
  const auto& field = scenario.field;
  std::uniform_real_distribution<double> x(-0.5 * field.play_length_mm, 0.5 * field.play_length_mm);
  std::uniform_real_distribution<double> y(-0.5 * field.play_width_mm, 0.5 * field.play_width_mm);
  std::uniform_real_distribution<double> heading(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> pan(world::deg_to_rad(-75), world::deg_to_rad(75));
  std::uniform_real_distribution<double> tilt(world::deg_to_rad(-35), world::deg_to_rad(5));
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

agent::KnownIllumination baseline_illumination(const scenario::Scenario& scenario, const scenario::Lighting& lighting,
                                               std::string name, std::uint64_t seed, int frames) {
  const std::vector<color::LabelledFrame> labelled = random_labelled_frames(scenario, lighting, frames, seed);
  std::vector<illumination::RgPdf> histograms;
  for (const auto& frame : labelled) histograms.push_back(illumination::rg_histogram(frame.image).pdf());
  std::mt19937_64 rng(seed + 1);
  color::TrainingOptions options;
  options.samples_per_label = 3000;
  options.model_choice.resamples = 20;
  const std::vector<std::string> names(color::kFieldColorNames.begin(), color::kFieldColorNames.end());
  color::TrainingResult trained = color::train_color_map(labelled, names, options, rng);
  return {std::move(name), std::move(trained.map), illumination::IlluminationModel(std::move(histograms))};
}

double segmentation_accuracy(const color::LabelImage& labels, const color::LabelImage& truth) {
  std::size_t labelled = 0, correct = 0;
  for (int row = 0; row < truth.rows; ++row) {
    for (int col = 0; col < truth.cols; ++col) {
      const color::Label expected = truth(row, col);
      if (expected == color::kUnknownLabel) continue;
      ++labelled;
      correct += labels(row, col) == expected;
    }
  }
  return labelled ? static_cast<double>(correct) / static_cast<double>(labelled) : 1.0;
}

scenario::Scenario with_lighting(scenario::Scenario scenario, scenario::LightingSchedule schedule) {
  scenario.lighting = std::move(schedule);
  return scenario;
}

std::string lighting_name(const scenario::Lighting& lighting) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.0f lux %.0f K", lighting.lux, lighting.cct_k);
  return buffer;
}

}  // namespace autocolor::experiments
