#pragma once
// The simulated ERS-7 as the daemon drives it: sim::SimulatedRobot plus lighting control while running and
// access to the ground truth.

#include <cstdint>

#include "robot/sim/simulated_robot.hpp"
#include "server/daemon/simulation_access.hpp"

namespace autocolor::daemon {

class SimulatedSource final : public sim::SimulatedRobot, public SimulationAccess {
 public:
  // Starts at the scenario's first start pose under its lighting schedule; noise and motion seeded from `seed`.
  SimulatedSource(scenario::Scenario scenario, std::uint64_t seed, double frame_rate_hz = 30);

  Lighting lighting() const override { return lighting_schedule().at(now()); }
  void change_lighting(const Lighting& target, LightingChange change, double duration_s) override;
  world::Pose2D true_pose() const override { return SimulatedRobot::true_pose(); }
  std::vector<color::LabelledFrame> render_labelled_frames(const Lighting& lighting, int count,
                                                           std::uint64_t seed) const override;
};

}  // namespace autocolor::daemon
