#include "server/daemon/simulated_source.hpp"

#include <stdexcept>

#include "robot/sim/random_views.hpp"

namespace autocolor::daemon {

SimulatedSource::SimulatedSource(scenario::Scenario scenario, std::uint64_t seed, double frame_rate_hz)
    : scenario_(std::move(scenario)),
      frame_period_s_(frame_rate_hz > 0 ? 1.0 / frame_rate_hz : throw std::invalid_argument("frame rate must be > 0")),
      simulator_(scenario_),
      motion_(scenario_.start_poses.at(0), {0.0, -0.3}),
      schedule_(scenario_.lighting),
      motion_rng_(seed),
      noise_rng_(seed + 1) {}

agent::RobotDescription SimulatedSource::describe() const {
  return {"simulated", simulator_.intrinsics(), true, std::nullopt};
}

std::optional<agent::CameraFrame> SimulatedSource::next_frame() {
  if (frames_ > 0) {
    motion_.step(frame_period_s_, motion_rng_);
    time_s_ = static_cast<double>(frames_) * frame_period_s_;
  }
  const world::CameraPose camera = world::camera_pose(motion_.true_pose(), motion_.head(), motion_.jitter());
  simulator_.render(camera, schedule_.at(time_s_), noise_rng_, frame_);
  agent::CameraFrame frame{frame_.image.clone(), time_s_, motion_.head(), frames_};
  ++frames_;
  return frame;
}

void SimulatedSource::change_lighting(const Lighting& target, LightingChange change, double duration_s) {
  if (change == LightingChange::Step || duration_s <= 0) {
    schedule_ = scenario::LightingSchedule::constant(target);
    return;
  }
  schedule_ = scenario::LightingSchedule({{time_s_, lighting(), scenario::Transition::Step},
                                          {time_s_ + duration_s, target, scenario::Transition::Ramp}});
}

std::vector<color::LabelledFrame> SimulatedSource::render_labelled_frames(const Lighting& lighting, int count,
                                                                          std::uint64_t seed) const {
  // Its own renderer, so a job's rendering never touches the loop's.
  return sim::render_labelled_frames(scenario_, lighting, count, seed);
}

}  // namespace autocolor::daemon
