#include "server/daemon/simulated_source.hpp"

#include "robot/sim/random_views.hpp"

namespace autocolor::daemon {

namespace {
sim::SimulatedRobotOptions options_with(std::uint64_t seed, double frame_rate_hz) {
  sim::SimulatedRobotOptions options;
  options.seed = seed;
  options.frame_rate_hz = frame_rate_hz;
  return options;
}
}  // namespace

SimulatedSource::SimulatedSource(scenario::Scenario scenario, std::uint64_t seed, double frame_rate_hz)
    : SimulatedRobot(std::move(scenario), options_with(seed, frame_rate_hz)) {}

void SimulatedSource::change_lighting(const Lighting& target, LightingChange change, double duration_s) {
  if (change == LightingChange::Step || duration_s <= 0) {
    set_lighting_schedule(scenario::LightingSchedule::constant(target));
    return;
  }
  set_lighting_schedule(scenario::LightingSchedule({{now(), lighting(), scenario::Transition::Step},
                                                    {now() + duration_s, target, scenario::Transition::Ramp}}));
}

std::vector<color::LabelledFrame> SimulatedSource::render_labelled_frames(const Lighting& lighting, int count,
                                                                          std::uint64_t seed) const {
  // Its own renderer, so a job's rendering never touches the loop's.
  return sim::render_labelled_frames(scenario(), lighting, count, seed);
}

}  // namespace autocolor::daemon
