#pragma once
// Walking to an absolute field target from the believed pose, and standing to look around, on a localizing
// robot. The walk is a relative motion (agent::Robot walks relative to where it is), so it is re-planned from
// the current estimate as the estimate improves on the way, around the field's objects (world::Router); the
// head sweeps meanwhile so landmarks keep coming into view. Time is the robot's.

#include <cstddef>
#include <functional>
#include <random>
#include <string>

#include "core/agent/head_scan.hpp"
#include "core/agent/localizing_robot.hpp"
#include "core/color/color_map.hpp"
#include "core/world/pose.hpp"
#include "core/world/route.hpp"

namespace autocolor::agent {

struct NavigationOptions {
  HeadScan scan;
  double replan_period_s = 1.0;  // the relative walk is re-planned from the estimate this often
  double arrival_distance_mm = 40;  // the believed pose is this close to the target when the walk ends
  double arrival_angle_rad = world::deg_to_rad(5);
  double max_walk_s = 60;  // a walk not arrived by then is stopped where it is
  world::RouteOptions route;

  std::string validation_error() const;  // empty when valid
};

enum class WalkOutcome { Arrived, TimedOut, SourceEnded };

struct WalkResult {
  WalkOutcome outcome = WalkOutcome::Arrived;
  double started_s = 0, finished_s = 0;  // robot time
  std::size_t frames = 0;
  std::size_t plans = 0;  // relative walks commanded
  world::Pose2D believed_pose;  // at the end
};

// Called after every step, e.g. to record or display it.
using FrameCallback = std::function<void(const LocalizedFrame&)>;

// Walks until the believed pose is within the arrival tolerance of `target` with the legs at rest, or the
// time runs out. Throws std::invalid_argument for invalid options.
WalkResult walk_to(LocalizingRobot& robot, const world::Pose2D& target, const color::ColorMap* map,
                   const NavigationOptions& options, std::mt19937_64& rng, const FrameCallback& on_frame = {});

// Stops walking and localizes for `duration_s` of robot time while the head sweeps.
WalkResult stand_and_scan(LocalizingRobot& robot, double duration_s, const color::ColorMap* map,
                          const HeadScan& scan, std::mt19937_64& rng, const FrameCallback& on_frame = {});

}  // namespace autocolor::agent
