#include "core/learning/known_color_tracker.hpp"

#include <algorithm>

namespace autocolor::learning {

KnownColorTracker::KnownColorTracker(agent::Robot& robot, const world::FieldStructure& field, std::mt19937_64& rng,
                                     const KnownColorTrackerOptions& options)
    : rng_(rng), min_uncertainty_(options.min_uncertainty), localizer_(robot, field, options.localizer) {}

std::optional<agent::CameraFrame> KnownColorTracker::next_frame(const color::ColorMap* known) {
  const agent::LocalizedFrame* step = localizer_.step(known, rng_);
  if (!step) return std::nullopt;
  return step->frame;
}

PoseUncertainty KnownColorTracker::uncertainty() const {
  const PoseUncertainty spread = filter_spread(localizer_.estimate());
  return {std::max(min_uncertainty_.position_mm, spread.position_mm),
          std::max(min_uncertainty_.heading_rad, spread.heading_rad)};
}

}  // namespace autocolor::learning
