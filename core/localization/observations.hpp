#pragma once
// The filter's view of a frame's recognised objects: the landmarks among them with their known positions.

#include <vector>

#include "core/localization/particle_filter.hpp"
#include "core/vision/objects.hpp"
#include "core/world/field.hpp"

namespace autocolor::localization {

// Appends to `out` (cleared first; keeps its capacity) one observation per detected landmark (beacons, goals;
// not the ball) whose confidence reaches `min_confidence` and that is not cut at the image's side, with the
// detection's pixel-size range error added.
void landmark_observations(const vision::FrameObjects& objects, const world::FieldStructure& structure,
                           std::vector<LandmarkObservation>& out, double min_confidence = 0.2);

}  // namespace autocolor::localization
