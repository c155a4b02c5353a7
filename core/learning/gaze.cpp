#include "core/learning/gaze.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/learning/structure_view.hpp"

namespace autocolor::learning {

namespace {
bool has_known_neighbour(const world::FieldObject& object, int band, const LearnedColors& known) {
  for (int other : {band - 1, band + 1})
    if (other >= 0 && other < static_cast<int>(object.bands.size()) &&
        known.knows(object.bands[static_cast<std::size_t>(other)].color))
      return true;
  return false;
}
}  // namespace

std::optional<Gaze> choose_gaze(const world::FieldStructure& field, const world::CameraIntrinsics& intrinsics,
                                const world::HeadGeometry& geometry, const world::Pose2D& body,
                                const PoseUncertainty& uncertainty, FieldColor color, const LearnedColors& known,
                                const ExtractionOptions& extraction, const GazeOptions& options) {
  std::optional<Gaze> best;
  double best_score = 0;
  for (std::size_t i = 0; i < field.objects.size(); ++i) {
    const world::FieldObject& object = field.objects[i];
    if (std::ranges::find(options.skipped_objects, static_cast<int>(i)) != options.skipped_objects.end()) continue;
    for (std::size_t b = 0; b < object.bands.size(); ++b) {
      if (object.bands[b].color != color) continue;
      // Aim from the neck at the band's middle on the object's axis.
      const double c = std::cos(body.theta), s = std::sin(body.theta);
      const Eigen::Vector2d neck(body.x + c * geometry.neck_forward_mm, body.y + s * geometry.neck_forward_mm);
      const Eigen::Vector2d to_object = object.position - neck;
      const double pan = world::normalize_angle(std::atan2(to_object.y(), to_object.x()) - body.theta);
      if (std::abs(pan) > options.max_pan_rad + 0.5) continue;  // behind: not worth a look
      const double middle = 0.5 * (object.bands[b].bottom_mm + object.bands[b].top_mm);
      const double tilt = std::atan2(middle - geometry.neck_height_mm, std::max(1.0, to_object.norm() - geometry.camera_forward_mm));
      Gaze gaze{{std::clamp(pan, -options.max_pan_rad, options.max_pan_rad),
                 std::clamp(tilt, options.min_tilt_rad, options.max_tilt_rad)},
                static_cast<int>(i), static_cast<int>(b), 0};
      const world::CameraPose camera = world::camera_pose(body, gaze.head, {}, geometry);
      const Surface part = Surface::part(gaze.object, gaze.band);
      const StructureView predicted = render_structure(field, intrinsics, camera);
      cv::Mat1b mask = predicted.mask_of(part);
      gaze.visible_pixels = cv::countNonZero(mask);
      if (gaze.visible_pixels == 0) continue;
      const int silhouette = predicted.silhouette_pixels(part);
      gaze.occluded_share = 1.0 - gaze.visible_pixels / std::max(1, silhouette);
      // The image shift one sigma of position error causes at the object's range (small-angle); the heading
      // error the extraction registers away by the known colors around the band.
      const double range = std::max(300.0, to_object.norm());
      const int margin = has_known_neighbour(object, gaze.band, known)
                             ? options.anchored_margin_px
                             : 1 + static_cast<int>(std::ceil(intrinsics.fx() * uncertainty.position_mm / range));
      if (margin < intrinsics.width && gaze.occluded_share <= extraction.max_occluded_share) {
        cv::erode(mask, mask, cv::getStructuringElement(cv::MORPH_RECT, {2 * margin + 1, 3}));
        gaze.expected_samples = cv::countNonZero(mask);
      }
      // Ties (nothing expected to survive the margin anywhere) go to the most visible band: look anyway.
      const double score = gaze.expected_samples + 1e-6 * gaze.visible_pixels;
      if (score > best_score) best_score = score, best = gaze;
    }
  }
  return best;
}

std::optional<double> choose_line_scan_heading(const world::FieldStructure& field,
                                               const world::CameraIntrinsics& intrinsics,
                                               const world::HeadGeometry& geometry, const world::Pose2D& position,
                                               std::span<const double> pans, std::span<const double> tilts,
                                               int margin_px, int headings) {
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {2 * margin_px + 1, 2 * margin_px + 1});
  std::optional<double> best;
  int best_pixels = 0;
  for (int turn = 1; turn < headings; ++turn) {
    const double heading = world::normalize_angle(position.theta + 2 * std::numbers::pi * turn / headings);
    int pixels = 0;
    for (double tilt : tilts)
      for (double pan : pans) {
        const world::Pose2D body{position.x, position.y, heading};
        cv::Mat1b lines = render_structure(field, intrinsics, world::camera_pose(body, {pan, tilt}, {}, geometry))
                              .mask_of(Surface::line());
        cv::erode(lines, lines, kernel);
        pixels += cv::countNonZero(lines);
      }
    if (pixels > best_pixels) best_pixels = pixels, best = heading;
  }
  return best;
}

}  // namespace autocolor::learning
