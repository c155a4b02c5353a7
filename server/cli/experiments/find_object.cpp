#include "server/cli/experiments/find_object.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autocolor::experiments {

std::optional<double> find_and_walk_to(agent::LocalizingRobot& robot, int object_index, const color::ColorMap* map,
                                       const FindObjectOptions& options, double time_limit_s, std::mt19937_64& rng,
                                       const StepDecision& done) {
  agent::Robot& legs = robot.robot();
  const double started_s = legs.now();
  double last_seen_s = -std::numeric_limits<double>::infinity();
  double last_plan_s = -std::numeric_limits<double>::infinity();
  double search_started_s = started_s;
  bool searching = true;
  world::HeadAngles head = options.search_scan.at(0);
  legs.set_head(head);
  while (legs.now() - started_s < time_limit_s) {
    const agent::LocalizedFrame* step = robot.step(map, rng);
    if (!step) return std::nullopt;
    if (done(*step)) return legs.now() - started_s;
    const double now = step->frame.time_s;
    const vision::Detection* seen = nullptr;
    if (step->objects)
      for (const vision::Detection& detection : step->objects->detections)
        if (detection.object_index == object_index) seen = &detection;
    if (seen) {
      last_seen_s = now;
      searching = false;
      const world::RangeBearing& at = seen->measurement;
      // Keep it in the middle of the view: the ball lies on the carpet, the camera 260 mm above it.
      head = {std::clamp(at.bearing, -1.5, 1.5), std::clamp(-std::atan2(230.0, at.range) + 0.15, -1.2, 0.0)};
      legs.set_head(head);
      if (now - last_plan_s >= options.replan_period_s) {
        const double go = std::max(0.0, at.range - options.approach_mm);
        legs.walk(agent::WalkCommand::relative({go * std::cos(at.bearing), go * std::sin(at.bearing), at.bearing}));
        last_plan_s = now;
      }
      continue;
    }
    if (now - last_seen_s < options.lost_after_s) continue;  // just out of view for a moment
    // Lost: stop and sweep the head; after a sweep without it, turn and sweep again.
    if (!searching) {
      searching = true;
      search_started_s = now;
      legs.stop_walking();
    }
    if (now - search_started_s >= options.turn_after_s && !legs.is_walking()) {
      legs.walk(agent::WalkCommand::relative({0, 0, options.turn_rad}));
      search_started_s = now;
    }
    legs.set_head(options.search_scan.at(now - started_s));
  }
  legs.stop_walking();
  return std::nullopt;
}

}  // namespace autocolor::experiments
