#include "core/agent/navigation.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace autocolor::agent {

namespace {
// One frame with the head following the scan, counted and passed to `on_frame`; null (and the outcome
// SourceEnded) when the source has no more frames.
const LocalizedFrame* look(LocalizingRobot& robot, const HeadScan& scan, const color::ColorMap* map,
                           std::mt19937_64& rng, const FrameCallback& on_frame, WalkResult& result) {
  robot.robot().set_head(scan.at(robot.robot().now()));
  const LocalizedFrame* step = robot.step(map, rng);
  if (!step) {
    result.outcome = WalkOutcome::SourceEnded;
    return nullptr;
  }
  ++result.frames;
  if (on_frame) on_frame(*step);
  return step;
}

void record_end(LocalizingRobot& robot, WalkResult& result) {
  result.finished_s = robot.robot().now();
  result.believed_pose = robot.believed_pose();
}
}  // namespace

std::string NavigationOptions::validation_error() const {
  if (!(scan.period_s > 0)) return "scan.period_s must be > 0";
  if (!(replan_period_s > 0)) return "replan_period_s must be > 0";
  if (!(arrival_distance_mm > 0) || !(arrival_angle_rad > 0)) return "arrival tolerances must be > 0";
  if (!(max_walk_s > 0)) return "max_walk_s must be > 0";
  if (const std::string error = route.validation_error(); !error.empty()) return "route: " + error;
  return {};
}

WalkResult walk_to(LocalizingRobot& robot, const world::Pose2D& target, const color::ColorMap* map,
                   const NavigationOptions& options, std::mt19937_64& rng, const FrameCallback& on_frame) {
  if (const std::string error = options.validation_error(); !error.empty())
    throw std::invalid_argument("NavigationOptions: " + error);
  Robot& legs = robot.robot();
  const world::Router router(robot.structure(), options.route);
  WalkResult result;
  result.started_s = legs.now();
  double planned_s = -std::numeric_limits<double>::infinity();
  for (;;) {
    const LocalizedFrame* step = look(robot, options.scan, map, rng, on_frame, result);
    if (!step) break;
    const double now = step->frame.time_s;
    const world::Pose2D remaining = world::between(target, step->estimate.mean);
    const bool close = std::hypot(remaining.x, remaining.y) <= options.arrival_distance_mm &&
                       std::abs(remaining.theta) <= options.arrival_angle_rad;
    if (close && !legs.is_walking()) {
      result.outcome = WalkOutcome::Arrived;
      break;
    }
    if (now - result.started_s >= options.max_walk_s) {
      legs.stop_walking();
      result.outcome = WalkOutcome::TimedOut;
      break;
    }
    if (close) {
      legs.stop_walking();  // the estimate says we are there; the next frame confirms at rest
    } else if (!legs.is_walking() || now - planned_s >= options.replan_period_s) {
      legs.walk(WalkCommand::absolute(world::next_leg(router, step->estimate.mean, target), step->estimate.mean));
      planned_s = now;
      ++result.plans;
    }
  }
  record_end(robot, result);
  return result;
}

WalkResult stand_and_scan(LocalizingRobot& robot, double duration_s, const color::ColorMap* map, const HeadScan& scan,
                          std::mt19937_64& rng, const FrameCallback& on_frame) {
  if (!(scan.period_s > 0)) throw std::invalid_argument("HeadScan: period_s must be > 0");
  Robot& legs = robot.robot();
  legs.stop_walking();
  WalkResult result;
  result.started_s = legs.now();
  while (legs.now() - result.started_s < duration_s)
    if (!look(robot, scan, map, rng, on_frame, result)) break;
  record_end(robot, result);
  return result;
}

}  // namespace autocolor::agent
