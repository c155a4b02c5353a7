#pragma once
// The particle filter while the light is in doubt. A lamp change makes the map in use label other colors' pixels,
// and the landmarks it then finds pull the filter away: in the daemon a tungsten step put the estimate 0.55–0.8 m
// off within the 2.3 s the adapter took to confirm the change, and the new light's learning session, which starts
// from that belief, scanned white where a beacon's yellow band was. So each 0.5 s test that finds the light within
// range marks the filter as a checkpoint; the first test out of range returns to it, moved by the odometry since,
// and what the map finds is set aside until a test is within range again or the adapter has acted on the change
// (another map in use, a close-up found, or a learning failed and the robot lives with its map).

#include <random>

#include "core/agent/illumination_adapter.hpp"
#include "core/agent/localizing_robot.hpp"

namespace autocolor::agent {

class LightDoubtGuard {
 public:
  // After adapter.observe() of the frame `localizer` stepped last.
  void after_observe(const AdaptationStep& adapted, LocalizingRobot& localizer, std::mt19937_64& rng);

 private:
  bool last_test_in_range_ = false;  // no checkpoint of an in-range test yet: nothing to return to
};

}  // namespace autocolor::agent
