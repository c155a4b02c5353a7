#pragma once
// The part of agent::Robot a recording or a fixed camera cannot do: it does not walk or turn its head, so its
// odometry stays zero.

#include "core/agent/robot.hpp"

namespace autocolor::sources {

class ImmobileRobot : public agent::Robot {
 public:
  world::Pose2D take_odometry() override { return {}; }
  void walk(const agent::WalkCommand&) override {}
  void stop_walking() override {}
  bool is_walking() const override { return false; }
  void set_head(const world::HeadAngles&) override {}
};

}  // namespace autocolor::sources
