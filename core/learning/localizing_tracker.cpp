#include "core/learning/localizing_tracker.hpp"

namespace autocolor::learning {

std::optional<agent::CameraFrame> LocalizingTracker::next_frame(const color::ColorMap* known) {
  const agent::LocalizedFrame* step = robot_.step(known, rng_);
  if (!step) return std::nullopt;
  return step->frame;
}

}  // namespace autocolor::learning
