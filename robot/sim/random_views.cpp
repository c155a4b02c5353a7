#include "robot/sim/random_views.hpp"

#include <numbers>

namespace autocolor::sim {

RandomView draw_random_view(const world::FieldStructure& field, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(-0.5 * field.play_length_mm, 0.5 * field.play_length_mm);
  std::uniform_real_distribution<double> y(-0.5 * field.play_width_mm, 0.5 * field.play_width_mm);
  std::uniform_real_distribution<double> heading(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> pan(world::deg_to_rad(-75), world::deg_to_rad(75));
  std::uniform_real_distribution<double> tilt(world::deg_to_rad(-35), world::deg_to_rad(5));
  RandomView view;
  // Braced initialisers evaluate left to right, so the draws keep their order.
  view.body = world::Pose2D{x(rng), y(rng), heading(rng)};
  view.head = world::HeadAngles{pan(rng), tilt(rng)};
  return view;
}

std::vector<color::LabelledFrame> render_labelled_frames(const scenario::Scenario& scenario,
                                                         const scenario::Lighting& lighting, int count,
                                                         std::uint64_t seed) {
  FrameSimulator simulator(scenario);
  std::mt19937_64 rng(seed);
  std::vector<color::LabelledFrame> frames;
  frames.reserve(static_cast<std::size_t>(count));
  SimulatedFrame frame;
  for (int i = 0; i < count; ++i) {
    const RandomView view = draw_random_view(scenario.field, rng);
    simulator.render(world::camera_pose(view.body, view.head), lighting, rng, frame);
    frames.push_back({frame.image.clone(), frame.labels.clone()});
  }
  return frames;
}

}  // namespace autocolor::sim
