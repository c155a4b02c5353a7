// THE property that makes the paper necessary (DESIGN §2): a color map trained under one light misclassifies many
// object pixels under another, while a map trained under each light stays accurate under its own.
#include <array>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/color/evaluation.hpp"
#include "core/color/training.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/frame_simulator.hpp"

namespace autocolor::sim {
namespace {

struct Light {
  const char* name;
  scenario::Lighting lighting;
};
constexpr std::array<Light, 3> kLights = {{{"1000 lux / 3500 K", {1000, 3500}},
                                           {"400 lux / 2300 K", {400, 2300}},
                                           {"1600 lux / 4000 K", {1600, 4000}}}};

// Frames from random poses on the field looking at the field's edge, where the objects are.
std::vector<color::LabelledFrame> frames(const scenario::Scenario& scenario, const scenario::Lighting& lighting,
                                         int count, std::uint64_t seed, bool objects_only) {
  FrameSimulator simulator(scenario);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(-2400, 2400), y(-1500, 1500), heading(-3.14159, 3.14159);
  std::uniform_real_distribution<double> pan(-1.2, 1.2), tilt(-0.5, 0.05);
  std::vector<color::LabelledFrame> out;
  SimulatedFrame frame;
  while (static_cast<int>(out.size()) < count) {
    simulator.render(world::camera_pose({x(rng), y(rng), heading(rng)}, {pan(rng), tilt(rng)}), lighting, rng, frame);
    color::LabelledFrame labelled{frame.image.clone(), frame.labels.clone()};
    if (objects_only) {
      // Score only the pixels of the field's objects (beacons, goals, ball), not carpet and lines.
      int object_pixels = 0;
      for (int r = 0; r < frame.labels.rows; ++r)
        for (int c = 0; c < frame.labels.cols; ++c) {
          if (frame.object_ids(r, c) < kFirstObjectId) labelled.labels(r, c) = color::kUnknownLabel;
          else if (labelled.labels(r, c) != color::kUnknownLabel) ++object_pixels;
        }
      if (object_pixels < 200) continue;
    }
    out.push_back(std::move(labelled));
  }
  return out;
}

TEST(CrossIllumination, AMapTrainedUnderOneLightFailsUnderAnother) {
  const scenario::Scenario scenario = scenario::load_scenario(std::string(AUTOCOLOR_SCENARIO_DIR) + "/default.json");
  const std::vector<std::string> names(color::kFieldColorNames.begin(), color::kFieldColorNames.end());
  color::TrainingOptions options;
  options.samples_per_label = 3000;
  options.model_choice.resamples = 12;

  std::array<color::ColorMap, 3> maps = [&] {
    std::vector<color::ColorMap> trained;
    for (std::size_t i = 0; i < kLights.size(); ++i) {
      std::mt19937_64 rng(17 + i);
      trained.push_back(color::train_color_map(frames(scenario, kLights[i].lighting, 30, 100 + i, false), names, options, rng).map);
    }
    return std::array<color::ColorMap, 3>{trained[0], trained[1], trained[2]};
  }();
  double accuracy[3][3];
  for (std::size_t test = 0; test < kLights.size(); ++test) {
    const std::vector<color::LabelledFrame> held_out = frames(scenario, kLights[test].lighting, 30, 900 + test, true);
    for (std::size_t train = 0; train < kLights.size(); ++train)
      accuracy[train][test] = 100 * color::evaluate_segmentation(maps[train], held_out, names).accuracy();
  }
  std::printf("object-pixel accuracy (%%), rows trained on, columns tested on:\n");
  for (std::size_t train = 0; train < kLights.size(); ++train) {
    std::printf("  %-18s", kLights[train].name);
    for (std::size_t test = 0; test < kLights.size(); ++test) std::printf(" %6.1f", accuracy[train][test]);
    std::printf("\n");
  }
  for (std::size_t i = 0; i < kLights.size(); ++i) EXPECT_GE(accuracy[i][i], 95.0) << kLights[i].name;
  const double worst_drop = std::max(accuracy[0][0] - accuracy[0][1], accuracy[0][0] - accuracy[0][2]);
  EXPECT_GE(worst_drop, 20.0);
}

}  // namespace
}  // namespace autocolor::sim
