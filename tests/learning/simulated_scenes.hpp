#pragma once
// Scenes for learning tests against the simulated ERS-7: the shipped scenarios and seeded ground-truth frames
// looking at the field's objects.

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/color/evaluation.hpp"
#include "core/learning/known_color_tracker.hpp"
#include "core/learning/learning_session.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/frame_simulator.hpp"
#include "robot/sim/simulated_robot.hpp"

namespace autocolor::learning::test {

inline const scenario::Scenario& default_scenario() {
  static const scenario::Scenario loaded = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/default.json");
  return loaded;
}

// Seeded camera poses on the field looking at its objects: a random body pose, the head panned towards a random
// object and tilted to its middle, so every frame shows something of the structure.
inline std::vector<world::CameraPose> looking_poses(const world::FieldStructure& field, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(-2300, 2300), y(-1500, 1500), jitter(-0.25, 0.25);
  std::uniform_int_distribution<std::size_t> pick(0, field.objects.size() - 1);
  std::vector<world::CameraPose> poses;
  while (static_cast<int>(poses.size()) < count) {
    const world::FieldObject& object = field.objects[pick(rng)];
    const world::Pose2D body{x(rng), y(rng), 0};
    const Eigen::Vector2d to = object.position - body.position();
    if (to.norm() < 500 || to.norm() > 3000) continue;
    const double heading = std::atan2(to.y(), to.x()) + jitter(rng);
    const double tilt = std::atan2(0.5 * object.top_mm() - 260, to.norm()) + 0.3 * jitter(rng);
    poses.push_back(world::camera_pose({body.x, body.y, heading}, {0, tilt}));
  }
  return poses;
}

// `count` ground-truth frames under the scenario's first light, from looking_poses(…, seed).
inline std::vector<color::LabelledFrame> ground_truth_frames(const scenario::Scenario& scene, int count, std::uint64_t seed) {
  sim::FrameSimulator simulator(scene);
  std::vector<color::LabelledFrame> frames;
  sim::SimulatedFrame frame;
  std::mt19937_64 rng(seed);
  for (const world::CameraPose& camera : looking_poses(scene.field, count, seed)) {
    simulator.render(camera, scene.lighting.at(0), rng, frame);
    frames.push_back({frame.image.clone(), frame.labels.clone()});
  }
  return frames;
}

// Green and white as the start scan learns them from `start` (a seeded session with no planned step).
inline SessionResult start_scan(const scenario::Scenario& scene, std::size_t start) {
  sim::SimulatedRobotOptions robot_options;
  robot_options.start_pose_index = start;
  robot_options.seed = 5;
  sim::SimulatedRobot robot(scene, robot_options);
  std::mt19937_64 rng(3), filter_rng(4);
  KnownColorTracker tracker(robot, scene.field, filter_rng);
  return run_learning_session(robot, scene.field, scene.start_poses.at(start), {}, tracker, {}, rng);
}

}  // namespace autocolor::learning::test
