#include "core/learning/known_color_tracker.hpp"

namespace autocolor::learning {

KnownColorTracker::KnownColorTracker(agent::Robot& robot, const world::FieldStructure& field, std::mt19937_64& rng,
                                     const KnownColorTrackerOptions& options)
    : rng_(rng), min_uncertainty_(options.min_uncertainty), localizer_(robot, field, options.localizer) {}

std::optional<agent::CameraFrame> KnownColorTracker::next_frame(const color::ColorMap* known) {
  const agent::LocalizedFrame* step = localizer_.step(known, rng_);
  if (!step) return std::nullopt;
  return step->frame;
}

PoseUncertainty KnownColorTracker::uncertainty() const { return floored_spread(localizer_.estimate(), min_uncertainty_); }

SessionStart believed_start(const localization::PoseEstimate& estimate, const KnownColorTrackerOptions& options) {
  return {estimate.mean, floored_spread(estimate, options.min_uncertainty)};
}

}  // namespace autocolor::learning
