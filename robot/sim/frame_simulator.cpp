#include "robot/sim/frame_simulator.hpp"

namespace autocolor::sim {

FrameSimulator::FrameSimulator(const scenario::Scenario& scenario, const SensorOptions& sensor,
                               const world::CameraIntrinsics& intrinsics)
    : scene_(scenario), renderer_(scene_, intrinsics), sensor_(intrinsics, sensor) {}

void FrameSimulator::render(const world::CameraPose& camera, const scenario::Lighting& lighting, std::mt19937_64& rng,
                            SimulatedFrame& out) {
  renderer_.render(camera, surfaces_);
  sensor_.expose(surfaces_, scene_.materials(), lighting, rng, out.image);
  surfaces_.labels(scene_.materials(), out.labels);
  surfaces_.object_id.copyTo(out.object_ids);
}

}  // namespace autocolor::sim
