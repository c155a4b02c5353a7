#include "server/cli/experiments/adaptation_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "core/color/label.hpp"
#include "core/illumination/rg_histogram.hpp"
#include "robot/sim/frame_simulator.hpp"
#include "robot/sim/random_views.hpp"

namespace autocolor::experiments {

std::vector<color::LabelledFrame> object_views(const scenario::Scenario& scenario, const scenario::Lighting& lighting,
                                               int per_object, std::uint64_t seed) {
  sim::FrameSimulator simulator(scenario);
  std::mt19937_64 rng(seed);
  const auto& field = scenario.field;
  std::uniform_real_distribution<double> distance(kObjectViewNearMm, kObjectViewFarMm);
  std::uniform_real_distribution<double> direction(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> aim_error(world::deg_to_rad(-15), world::deg_to_rad(15));
  std::vector<color::LabelledFrame> frames;
  sim::SimulatedFrame frame;
  for (const world::FieldObject& object : field.objects) {
    if (object.kind == world::ObjectKind::Robot) continue;
    for (int i = 0; i < per_object; ++i) {
      // A standpoint inside the playing area at a random distance and direction from the object.
      Eigen::Vector2d at;
      do {
        const double d = distance(rng), a = direction(rng);
        at = object.position + d * Eigen::Vector2d(std::cos(a), std::sin(a));
      } while (std::abs(at.x()) > 0.5 * field.play_length_mm || std::abs(at.y()) > 0.5 * field.play_width_mm);
      const Eigen::Vector2d to = object.position - at;
      const world::Pose2D body{at.x(), at.y(), std::atan2(to.y(), to.x()) + aim_error(rng)};
      // Tilted to the object's middle height, as a person aims the camera at what they will label.
      const double middle_mm = 0.5 * object.top_mm() - world::HeadGeometry{}.neck_height_mm;
      const world::HeadAngles head{0, std::clamp(std::atan2(middle_mm, to.norm()) + aim_error(rng), -1.2, 0.5)};
      simulator.render(world::camera_pose(body, head), lighting, rng, frame);
      frames.push_back({frame.image.clone(), frame.labels.clone()});
    }
  }
  return frames;
}

agent::KnownIllumination baseline_illumination(const scenario::Scenario& scenario, const scenario::Lighting& lighting,
                                               std::string name, std::uint64_t seed, int frames) {
  std::vector<color::LabelledFrame> labelled = sim::render_labelled_frames(scenario, lighting, frames, seed);
  // The statistics are the random frames' (images met while moving about); the map also learns from views of
  // every object, so that no color is missing (30 random frames may never see the small ball).
  std::vector<illumination::RgPdf> histograms;
  for (const auto& frame : labelled) histograms.push_back(illumination::rg_histogram(frame.image).pdf());
  for (auto& view : object_views(scenario, lighting, kObjectViewsPerObject, seed + 2)) labelled.push_back(std::move(view));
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
