#include "core/localization/observations.hpp"

namespace autocolor::localization {

void landmark_observations(const vision::FrameObjects& objects, const world::FieldStructure& structure,
                           std::vector<LandmarkObservation>& out, double min_confidence) {
  out.clear();
  for (const vision::Detection& detection : objects.detections) {
    const world::FieldObject& object = structure.objects[static_cast<std::size_t>(detection.object_index)];
    // Cut at the side or hidden there, its bearing is the visible part's, not the centre's the landmark's
    // position stands for.
    if (!object.is_landmark || detection.confidence < min_confidence || detection.cut_at_side ||
        detection.hidden_at_side)
      continue;
    out.push_back({object.position, detection.measurement.range, detection.measurement.bearing, detection.range_sd_mm});
  }
}

}  // namespace autocolor::localization
