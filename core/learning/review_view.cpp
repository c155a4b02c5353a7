#include "core/learning/review_view.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace autocolor::learning {

double sight_bearing(const world::FieldStructure& field, int object, const world::Pose2D& pose) {
  const Eigen::Vector2d sight = pose.position() - field.objects.at(static_cast<std::size_t>(object)).position;
  return std::atan2(sight.y(), sight.x());
}

double sight_change(double bearing, std::span<const double> seen) {
  if (seen.empty()) throw std::invalid_argument("sight_change: no bearing seen to compare with");
  double least = std::numbers::pi;
  for (double other : seen) least = std::min(least, std::abs(world::normalize_angle(bearing - other)));
  return least;
}

std::vector<ReviewCandidate> review_candidates(const world::FieldStructure& field, const world::Router& router,
                                               const world::Pose2D& here, FieldColor color,
                                               std::span<const int> skipped_objects, std::span<const double> seen,
                                               const ReviewOptions& options) {
  std::vector<ReviewCandidate> candidates;
  for (int turn = 0; turn < options.closing_headings; ++turn)
    candidates.push_back({.pose = {here.x, here.y,
                                   world::normalize_angle(here.theta + 2 * std::numbers::pi * turn / options.closing_headings)}});
  for (std::size_t object = 0; object < field.objects.size(); ++object) {
    if (std::ranges::find(skipped_objects, static_cast<int>(object)) != skipped_objects.end()) continue;
    if (std::ranges::none_of(field.objects[object].bands, [&](const world::ColorBand& band) { return band.color == color; }))
      continue;
    const Eigen::Vector2d centre = field.objects[object].position;
    for (double range : options.ranges_mm)
      for (int bearing = 0; bearing < 12; ++bearing) {
        const double angle = bearing * std::numbers::pi / 6;
        const Eigen::Vector2d position = centre + range * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        if (!router.can_stand(position)) continue;
        const world::Pose2D facing{position.x(), position.y(), world::normalize_angle(angle + std::numbers::pi)};
        candidates.push_back({facing, (position - here.position()).norm(), static_cast<int>(object),
                              sight_change(sight_bearing(field, static_cast<int>(object), facing), seen)});
      }
  }
  return candidates;
}

std::optional<double> predict_review_look(const ReviewLookModel& model, const ReviewCandidate& candidate,
                                          std::span<const double> seen, double min_expected_samples) {
  GazeOptions looked = model.gaze;
  if (candidate.object >= 0)
    for (int other = 0; other < static_cast<int>(model.field.objects.size()); ++other)
      if (other != candidate.object) looked.skipped_objects.push_back(other);
  const std::optional<Gaze> predicted = choose_gaze(model.field, model.intrinsics, model.head_geometry, candidate.pose,
                                                     model.uncertainty, model.color, model.known, model.extraction,
                                                     looked);
  if (!predicted || predicted->expected_samples < min_expected_samples) return std::nullopt;
  return sight_change(sight_bearing(model.field, predicted->object, candidate.pose), seen);
}

std::optional<ReviewCandidate> choose_review_view(std::vector<ReviewCandidate> candidates,
                                                  const ReviewPrediction& predict, double sight_tolerance_rad) {
  // Those whose change is unknown are predicted all (the turns: a handful); the rest wait, most changed first.
  std::vector<ReviewCandidate> predicted, waiting;
  for (ReviewCandidate& candidate : candidates) {
    if (candidate.sight_change) {
      waiting.push_back(candidate);
    } else if (const std::optional<double> change = predict(candidate)) {
      candidate.sight_change = change;
      predicted.push_back(candidate);
    }
  }
  double most_change = -1;
  for (const ReviewCandidate& candidate : predicted) most_change = std::max(most_change, *candidate.sight_change);
  std::ranges::stable_sort(waiting, std::ranges::greater{}, [](const ReviewCandidate& c) { return *c.sight_change; });
  std::size_t tried = 0;  // the first waiting, predicted: all short of enough but perhaps the last
  while (tried < waiting.size() && *waiting[tried].sight_change > most_change) {
    if (predict(waiting[tried++])) {
      most_change = *waiting[tried - 1].sight_change;
      predicted.push_back(waiting[tried - 1]);
      break;
    }
  }
  waiting.erase(waiting.begin(), waiting.begin() + static_cast<std::ptrdiff_t>(tried));
  if (most_change < 0) return std::nullopt;
  // The nearest within the tolerance: of the predicted, or the first predicted of the waiting in rising distance.
  const double least_change = most_change - sight_tolerance_rad;
  const ReviewCandidate* best = nullptr;
  for (const ReviewCandidate& candidate : predicted)
    if (*candidate.sight_change >= least_change && (!best || candidate.distance_mm < best->distance_mm)) best = &candidate;
  std::erase_if(waiting, [&](const ReviewCandidate& candidate) { return *candidate.sight_change < least_change; });
  std::ranges::stable_sort(waiting, {}, &ReviewCandidate::distance_mm);
  for (const ReviewCandidate& candidate : waiting) {
    if (best && candidate.distance_mm >= best->distance_mm) break;
    if (predict(candidate)) return candidate;
  }
  return *best;
}

}  // namespace autocolor::learning
