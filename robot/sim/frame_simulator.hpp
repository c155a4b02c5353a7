#pragma once
// One simulated camera frame with its ground truth, seen from any camera pose under any light.

#include <random>

#include "core/color/ycbcr.hpp"
#include "core/world/camera.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/renderer.hpp"
#include "robot/sim/scene.hpp"
#include "robot/sim/sensor.hpp"

namespace autocolor::sim {

struct SimulatedFrame {
  color::YccImage image;     // what the camera delivers
  color::LabelImage labels;  // FieldColor value per pixel, kUnknownLabel for background and clutter
  cv::Mat1b object_ids;      // see scene.hpp
};

// Owns the scene, renderer and sensor; neither copyable nor movable (the renderer refers to the scene).
class FrameSimulator {
 public:
  explicit FrameSimulator(const scenario::Scenario& scenario, const SensorOptions& sensor = {},
                          const world::CameraIntrinsics& intrinsics = {});
  FrameSimulator(const FrameSimulator&) = delete;
  FrameSimulator& operator=(const FrameSimulator&) = delete;

  // Noise comes from `rng` only. Allocates nothing once `out` has held a frame.
  void render(const world::CameraPose& camera, const scenario::Lighting& lighting, std::mt19937_64& rng,
              SimulatedFrame& out);

  const Scene& scene() const { return scene_; }
  const world::CameraIntrinsics& intrinsics() const { return renderer_.intrinsics(); }

 private:
  Scene scene_;
  SceneRenderer renderer_;
  CameraSensor sensor_;
  SurfaceImage surfaces_;
};

}  // namespace autocolor::sim
