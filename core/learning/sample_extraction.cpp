#include "core/learning/sample_extraction.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <numbers>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/learning/internal/anchor.hpp"
#include "core/learning/internal/chroma_blob.hpp"
#include "core/learning/internal/known_colors.hpp"
#include "core/learning/internal/sample_spread.hpp"
#include "core/learning/internal/view_registration.hpp"

namespace autocolor::learning {

std::string_view name_of(Rejection rejection) {
  switch (rejection) {
    case Rejection::None: return "none";
    case Rejection::NotInView: return "not_in_view";
    case Rejection::TooFewPixels: return "too_few_pixels";
    case Rejection::Occluded: return "occluded";
    case Rejection::TooSpread: return "too_spread";
    case Rejection::Unanchored: return "unanchored";
  }
  return "unknown";
}

std::string ExtractionOptions::validation_error() const {
  if (margin_px < 0 || anchored_margin_px < 0 || max_margin_px < margin_px) return "margins must satisfy 0 <= margin_px <= max_margin_px, anchored_margin_px >= 0";
  if (!(uncertainty_sigmas >= 0)) return "uncertainty_sigmas must be >= 0";
  if (anchor_search_px < 0 || min_anchor_pixels < 1) return "anchor_search_px must be >= 0 and min_anchor_pixels >= 1";
  if (!(min_anchor_scale > 0 && min_anchor_scale <= 1 && max_anchor_scale >= 1)) return "anchor scales must satisfy 0 < min <= 1 <= max";
  if (!(own_blob_scale_sigmas >= 0 && min_own_blob_scale_error >= 0)) return "own_blob_scale_sigmas and min_own_blob_scale_error must be >= 0";
  if (min_pixels < 2) return "min_pixels must be >= 2 (a model needs two samples)";
  if (!(max_occluded_share >= 0 && max_occluded_share <= 1)) return "max_occluded_share must be in [0, 1]";
  if (!(max_chroma_sd > 0 && outlier_sds > 0)) return "max_chroma_sd and outlier_sds must be > 0";
  if (!(max_shading_share >= 0 && max_shading_share < 1)) return "max_shading_share must lie in [0, 1)";
  if (!(face_chroma_share >= 0)) return "face_chroma_share must be >= 0";
  if (!(max_outlier_share >= 0 && max_outlier_share < 1)) return "max_outlier_share must be in [0, 1)";
  if (!(min_censored_share > 0 && min_censored_share <= 1)) return "min_censored_share must be in (0, 1]";
  if (!(max_censored_luma >= 0)) return "max_censored_luma must be >= 0";
  if (std::string error = response.validation_error(); !error.empty()) return "response: " + error;
  if (!(min_unknown_share >= 0 && min_unknown_share <= 1)) return "min_unknown_share must be in [0, 1]";
  return {};
}

namespace {

struct Context {
  const world::FieldStructure& field;
  const world::CameraIntrinsics& intrinsics;
  const BelievedView& view;
  const world::CameraPose& camera;
  const StructureView& predicted;
  const color::YccImage& frame;
  const color::LabelImage& classified;  // the frame under the known colors' map; empty without one
  const internal::KnownColorLabels& known;
  const std::array<std::span<const cv::Vec3b>, color::kFieldColorCount>& fitted_samples;  // per known color
  const FieldColor color;
  const ExtractionOptions& options;
};

std::string describe(const world::FieldStructure& field, const Surface& surface) {
  switch (surface.kind) {
    case SurfaceKind::Carpet: return "carpet";
    case SurfaceKind::Line: return "lines";
    case SurfaceKind::ObjectPart: {
      const world::FieldObject& object = field.objects.at(static_cast<std::size_t>(surface.object));
      const auto color = surface_color(field, surface);
      return object.id + " " + std::string(color ? color::name_of(*color) : "uncolored") + " part";
    }
    case SurfaceKind::Nothing: break;
  }
  return "nothing";
}

// How the region was registered, for the messages.
std::string registration_tag(const ExtractionResult& result) {
  std::string how = result.anchored ? "anchored" : result.blob_registered ? "own blob" : result.view_registered ? "registered" : "";
  if (result.found_by_carpet) how += how.empty() ? "found by the carpet" : ", found by the carpet";
  return how.empty() ? "" : " (" + how + ")";
}

std::vector<Surface> surfaces_of_color(const world::FieldStructure& field, FieldColor color) {
  if (color == FieldColor::Green) return {Surface::carpet()};
  std::vector<Surface> surfaces;
  if (color == FieldColor::White) {
    // The lines, and the beacons' poles (white below their bands).
    surfaces.push_back(Surface::line());
    for (std::size_t i = 0; i < field.objects.size(); ++i)
      if (field.objects[i].kind == world::ObjectKind::Beacon)
        surfaces.push_back(Surface::part(static_cast<int>(i), Surface::kBelowBands));
    return surfaces;
  }
  for (std::size_t i = 0; i < field.objects.size(); ++i)
    for (std::size_t band = 0; band < field.objects[i].bands.size(); ++band)
      if (field.objects[i].bands[band].color == color)
        surfaces.push_back(Surface::part(static_cast<int>(i), static_cast<int>(band)));
  return surfaces;
}

// The region's pixel of median depth (an object part's, a surface's middle), or none for an empty region.
std::optional<cv::Point> median_depth_pixel(const Context& context, const cv::Mat1b& region) {
  std::vector<std::pair<float, cv::Point>> depths;
  for (int v = 0; v < region.rows; ++v)
    for (int u = 0; u < region.cols; ++u)
      if (region(v, u)) depths.push_back({context.predicted.depth_mm(v, u), {u, v}});
  if (depths.empty()) return std::nullopt;
  const auto middle = depths.begin() + static_cast<std::ptrdiff_t>(depths.size() / 2);
  std::nth_element(depths.begin(), middle, depths.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  return middle->second;
}

// The field points where pose error moves the region most: its pixels of least and greatest column and row
// (scale errors move edges most) and its pixel of median depth. None for an empty region.
std::vector<Eigen::Vector3d> probe_points(const Context& context, const cv::Mat1b& region) {
  const std::optional<cv::Point> middle = median_depth_pixel(context, region);
  if (!middle) return {};
  cv::Point left(region.cols, 0), right(-1, 0), top(0, region.rows), bottom(0, -1);
  for (int v = 0; v < region.rows; ++v)
    for (int u = 0; u < region.cols; ++u) {
      if (!region(v, u)) continue;
      if (u < left.x) left = {u, v};
      if (u > right.x) right = {u, v};
      if (v < top.y) top = {u, v};
      if (v > bottom.y) bottom = {u, v};
    }
  std::vector<Eigen::Vector3d> points;
  for (const cv::Point& pixel : {*middle, left, right, top, bottom})
    points.push_back(context.camera.position + context.predicted.depth_mm(pixel.y, pixel.x) *
                                                   world::pixel_ray(context.intrinsics, context.camera, pixel.x + 0.5, pixel.y + 0.5));
  return points;
}

// How far (pixels, per image axis) the points move at most when the body is off by one sigma: every direction
// of position error (8) with heading off by -sigma, 0, +sigma.
cv::Point2d pixel_shift(const Context& context, const std::vector<Eigen::Vector3d>& points,
                        const PoseUncertainty& sigma) {
  cv::Point2d shift(0, 0);
  if (sigma.position_mm == 0 && sigma.heading_rad == 0) return shift;
  for (int direction = 0; direction < 8; ++direction) {
    const double angle = direction * std::numbers::pi / 4;
    for (double heading : {-sigma.heading_rad, 0.0, sigma.heading_rad}) {
      const world::Pose2D body{context.view.body.x + sigma.position_mm * std::cos(angle),
                               context.view.body.y + sigma.position_mm * std::sin(angle),
                               context.view.body.theta + heading};
      const world::CameraPose moved_camera = world::camera_pose(body, context.view.head, {}, context.view.geometry);
      for (const Eigen::Vector3d& point : points) {
        const auto seen = world::project(context.intrinsics, context.camera, point);
        const auto moved = world::project(context.intrinsics, moved_camera, point);
        if (!seen || !moved) continue;
        shift.x = std::max(shift.x, std::abs(moved->x() - seen->x()));
        shift.y = std::max(shift.y, std::abs(moved->y() - seen->y()));
      }
    }
  }
  return shift;
}

internal::AnchorOptions anchor_options(const ExtractionOptions& options) {
  return {options.anchor_search_px, options.min_anchor_pixels, options.min_anchor_scale, options.max_anchor_scale, std::nullopt};
}

struct AnchorSearch {
  std::optional<internal::Registration> registration;
  // A band of the same object, of a known color, predicted large enough in view to anchor, when none anchored.
  std::optional<FieldColor> missing;
};

// Registers the predicted region by the first band of the same object whose color is known and which the
// current map finds beside it.
AnchorSearch anchor_region(const Context& context, const Surface& surface) {
  AnchorSearch search;
  if (surface.kind != SurfaceKind::ObjectPart || context.classified.empty()) return search;
  const world::FieldObject& object = context.field.objects.at(static_cast<std::size_t>(surface.object));
  for (std::size_t band = 0; band < object.bands.size(); ++band) {
    const FieldColor anchor_color = object.bands[band].color;
    const auto label = context.known[color::label_of(anchor_color)];
    if (static_cast<int>(band) == surface.band || anchor_color == context.color || !label) continue;
    const cv::Mat1b predicted = context.predicted.mask_of(Surface::part(surface.object, static_cast<int>(band)));
    cv::Mat1b observed;
    cv::compare(context.classified, *label, observed, cv::CMP_EQ);
    search.registration = internal::register_by_anchor(predicted, observed, anchor_options(context.options));
    if (search.registration) {
      search.missing.reset();
      return search;
    }
    if (cv::countNonZero(predicted) >= context.options.min_anchor_pixels) search.missing = anchor_color;
  }
  return search;
}

// Pixels the current map does not give a known color other than the target's (255); all of them without a map.
cv::Mat1b not_other_known_colors(const Context& context) {
  if (context.classified.empty()) return cv::Mat1b(context.frame.size(), static_cast<std::uint8_t>(255));
  cv::Mat1b allowed_label(1, 256, static_cast<std::uint8_t>(255));
  for (std::size_t c = 0; c < color::kFieldColorCount; ++c)
    if (context.known[c] && c != color::label_of(context.color)) allowed_label(0, *context.known[c]) = 0;
  cv::Mat1b allowed;
  cv::LUT(context.classified, allowed_label, allowed);
  return allowed;
}

// The pixels of `region` the map gives another known color that could not be another view of the surface that
// color's samples came from (internal::could_be_one_surface), and the names of those colors.
struct BeyondSamples {
  cv::Mat1b mask;
  int pixels = 0;
  std::string colors;
};

BeyondSamples beyond_their_samples(const Context& context, const cv::Mat1b& region) {
  const ExtractionOptions& options = context.options;
  BeyondSamples beyond{cv::Mat1b::zeros(region.size()), 0, {}};
  for (std::size_t c = 0; c < color::kFieldColorCount; ++c) {
    const std::span<const cv::Vec3b> fitted = context.fitted_samples[c];
    if (!context.known[c] || c == color::label_of(context.color) || fitted.empty()) continue;
    cv::Mat1b of_color;
    cv::compare(context.classified, *context.known[c], of_color, cv::CMP_EQ);
    of_color &= region;
    std::vector<cv::Vec3b> pixels;
    for (int v = 0; v < of_color.rows; ++v)
      for (int u = 0; u < of_color.cols; ++u)
        if (of_color(v, u)) pixels.push_back(context.frame(v, u));
    if (pixels.empty() || internal::could_be_one_surface(fitted, pixels, options.outlier_sds,
                                                         options.max_shading_share, options.face_chroma_share,
                                                         options.max_chroma_sd))
      continue;
    beyond.mask |= of_color;
    beyond.pixels += static_cast<int>(pixels.size());
    beyond.colors += (beyond.colors.empty() ? "" : ", ") + std::string(color::kFieldColorNames[c]);
  }
  return beyond;
}

// Registers an object part's predicted region by the part's own blob in the frame (internal/chroma_blob.hpp).
// The blob grows onto whatever of its chroma touches it, so its size is held to what the pose's position
// error can change: the part's apparent size goes as 1 / depth.
std::optional<internal::Registration> register_by_own_blob(const Context& context, const Surface& surface,
                                                           const cv::Mat1b& region, const cv::Mat1b& allowed) {
  if (!context.options.own_blob_registration || surface.kind != SurfaceKind::ObjectPart) return std::nullopt;
  const std::optional<cv::Mat1b> blob = internal::chroma_blob(context.frame, region, allowed, {});
  if (!blob) return std::nullopt;
  const std::optional<cv::Point> middle = median_depth_pixel(context, region);
  if (!middle) return std::nullopt;
  const double depth = context.predicted.depth_mm(middle->y, middle->x);
  const double reach = context.options.own_blob_scale_sigmas * context.view.uncertainty.position_mm;
  internal::AnchorOptions options = anchor_options(context.options);
  options.max_scale_error = std::max(context.options.min_own_blob_scale_error, reach / std::max(depth - reach, 1.0));
  return internal::register_by_anchor(region, *blob, options);
}

// The shift aligning the predicted known-color surfaces near `region` with the frame's classification, when
// the pose is uncertain and something is known.
std::optional<cv::Point> register_view(const Context& context, const cv::Mat1b& region) {
  const PoseUncertainty& sigma = context.view.uncertainty;
  if (context.classified.empty() || (sigma.position_mm == 0 && sigma.heading_rad == 0)) return std::nullopt;
  // Both images as classes: a known field color's label, or 255.
  cv::Mat1b predicted_class(1, 256, static_cast<std::uint8_t>(255)), observed_class(1, 256, static_cast<std::uint8_t>(255));
  for (std::size_t c = 0; c < color::kFieldColorCount; ++c)
    if (context.known[c]) {
      predicted_class(0, static_cast<int>(c)) = static_cast<std::uint8_t>(c);
      observed_class(0, *context.known[c]) = static_cast<std::uint8_t>(c);
    }
  cv::Mat1b predicted, observed;
  cv::LUT(context.predicted.labels, predicted_class, predicted);
  cv::LUT(context.classified, observed_class, observed);
  const cv::Point2d reach = pixel_shift(context, probe_points(context, region), sigma);
  const internal::ViewRegistrationOptions options{
      std::clamp(static_cast<int>(std::ceil(2 * reach.x)), 2, context.options.max_registration_shift_px),
      std::clamp(static_cast<int>(std::ceil(2 * reach.y)), 2, context.options.max_registration_shift_px / 2), 24, 0.02,
      0.1};
  return internal::register_view(predicted, observed, cv::boundingRect(region), options);
}

// Lines too thin for the margin pose error needs, found by the known carpet around them instead: the predicted
// lines grown by that margin, less every pixel of a known color (their edges, which mix in the carpet, eroded by
// the exact-pose margin), within the carpet's interior (away from its edge and from objects by the same margin,
// so that a misplaced prediction cannot reach the wall or an object). Nothing when the carpet is not known.
std::optional<cv::Mat1b> lines_found_by_carpet(const Context& context, const cv::Mat1b& predicted, int margin_x,
                                               int margin_y, const cv::Mat1b& allowed) {
  if (context.classified.empty() || !context.known[color::label_of(FieldColor::Green)]) return std::nullopt;
  const cv::Mat reach = cv::getStructuringElement(cv::MORPH_RECT, {2 * margin_x + 1, 2 * margin_y + 1});
  cv::Mat1b near_lines, carpet_interior, unknown;
  cv::dilate(predicted, near_lines, reach);
  cv::bitwise_or(context.predicted.mask_of(Surface::carpet()), context.predicted.mask_of(Surface::line()), carpet_interior);
  cv::erode(carpet_interior, carpet_interior, reach);
  const int edge = context.options.margin_px;
  cv::erode(allowed, unknown, cv::getStructuringElement(cv::MORPH_RECT, {2 * edge + 1, 2 * edge + 1}));
  cv::Mat1b found;
  cv::bitwise_and(near_lines, carpet_interior, found);
  cv::bitwise_and(found, unknown, found);
  return found;
}

ExtractionResult sample_surface(const Context& context, const Surface& surface) {
  const ExtractionOptions& options = context.options;
  ExtractionResult result;
  result.surface = surface;
  const std::string name = describe(context.field, surface);
  cv::Mat1b region = context.predicted.mask_of(surface);
  result.predicted_pixels = static_cast<std::size_t>(cv::countNonZero(region));
  result.silhouette_pixels = result.predicted_pixels;
  if (surface.kind == SurfaceKind::ObjectPart)
    result.silhouette_pixels = static_cast<std::size_t>(context.predicted.silhouette_pixels(surface));
  if (result.silhouette_pixels == 0) {
    result.message = name + " is not in view";
    return result;
  }
  result.occluded_share = 1.0 - static_cast<double>(result.predicted_pixels) / static_cast<double>(result.silhouette_pixels);
  if (result.occluded_share > options.max_occluded_share) {
    result.rejection = Rejection::Occluded;
    std::ostringstream message;
    message << name << ": " << std::lround(100 * result.occluded_share) << "% hidden behind other objects (at most "
            << std::lround(100 * options.max_occluded_share) << "%)";
    result.message = message.str();
    result.mask = region;
    return result;
  }

  const cv::Mat1b allowed = not_other_known_colors(context);
  int margin_x = options.anchored_margin_px, margin_y = options.anchored_margin_px;
  const auto take_registration = [&](const internal::Registration& registration) {
    const cv::Rect box = cv::boundingRect(region);
    result.anchor_shift = registration.shift({box.x + 0.5 * box.width, box.y + 0.5 * box.height});
    region = internal::apply_registration(region, registration);
  };
  const AnchorSearch anchor = anchor_region(context, surface);
  if (anchor.registration) {
    result.anchored = true;
    take_registration(*anchor.registration);
  } else if (const auto own = register_by_own_blob(context, surface, region, allowed)) {
    result.blob_registered = true;
    take_registration(*own);
  } else if (anchor.missing) {
    // The known band should be in view beside it and is not where the pose puts it: the pose is off by more than
    // the anchor search, and the view registration would slide the region onto whatever unknown lies there
    // (a pink band's region slid onto the carpet's shadow, chroma sd 7, recall 0).
    result.rejection = Rejection::Unanchored;
    result.message = name + ": its known " + std::string(color::name_of(*anchor.missing)) +
                     " band is predicted in view but not found near its prediction; the view is misplaced";
    result.mask = region;
    return result;
  } else {
    PoseUncertainty residual = context.view.uncertainty;
    if (const auto shift = register_view(context, region); shift) {
      // The shift took out the heading error; the position error's parallax remains.
      result.view_registered = true;
      result.anchor_shift = {static_cast<double>(shift->x), static_cast<double>(shift->y)};
      region = internal::apply_registration(region, {{1, static_cast<double>(shift->x)}, {1, static_cast<double>(shift->y)}});
      residual.heading_rad = 0;
    }
    const cv::Point2d shift = pixel_shift(context, probe_points(context, region), residual);
    auto margin = [&options](double pixels) {
      return options.margin_px + static_cast<int>(std::ceil(options.uncertainty_sigmas * pixels - 1e-9));
    };
    margin_x = margin(shift.x);
    margin_y = margin(shift.y);
    if (std::max(margin_x, margin_y) > options.max_margin_px) {
      result.rejection = Rejection::TooFewPixels;
      std::ostringstream message;
      message << name << ": the pose is too uncertain, its error would need a " << margin_x << "x" << margin_y
              << " px margin (at most " << options.max_margin_px << ")";
      result.message = message.str();
      result.margin_x_px = margin_x;
      result.margin_y_px = margin_y;
      return result;
    }
  }
  result.margin_x_px = margin_x;
  result.margin_y_px = margin_y;
  const cv::Mat1b registered = region.clone();
  if (margin_x > 0 || margin_y > 0)
    cv::erode(region, region, cv::getStructuringElement(cv::MORPH_RECT, {2 * margin_x + 1, 2 * margin_y + 1}));
  if (surface.kind == SurfaceKind::Line && cv::countNonZero(region) < static_cast<int>(options.min_pixels))
    if (std::optional<cv::Mat1b> found = lines_found_by_carpet(context, registered, margin_x, margin_y, allowed)) {
      result.found_by_carpet = true;
      region = std::move(*found);
    }

  // Pixels the current map already gives another known color are not samples of this one.
  std::string beyond_note;
  if (!context.classified.empty()) {
    const int before = cv::countNonZero(region);
    const cv::Mat1b unmasked = region.clone();
    cv::bitwise_and(region, allowed, region);
    // A region the map finds mostly in other known colors was put on them by a wrong pose or registration, unless
    // they are unlike those colors' samples.
    if (before > 0 && cv::countNonZero(region) < options.min_unknown_share * before) {
      const BeyondSamples beyond = beyond_their_samples(context, unmasked);
      if (beyond.pixels > 0 && cv::countNonZero(region | beyond.mask) >= options.min_unknown_share * before) {
        region |= beyond.mask;
        beyond_note = "; " + std::to_string(beyond.pixels) + " pixels the map calls " + beyond.colors +
                      " are unlike its samples, another surface";
      }
    }
    if (before > 0 && cv::countNonZero(region) < options.min_unknown_share * before) {
      result.rejection = Rejection::TooSpread;
      std::ostringstream message;
      message << name << registration_tag(result) << ": "
              << before - cv::countNonZero(region) << " of " << before << " pixels are other known colors (";
      const char* separator = "";
      for (std::size_t c = 0; c < color::kFieldColorCount; ++c) {
        if (!context.known[c] || c == color::label_of(context.color)) continue;
        cv::Mat1b of_color;
        cv::compare(context.classified, *context.known[c], of_color, cv::CMP_EQ);
        cv::bitwise_and(of_color, unmasked, of_color);
        if (const int pixels = cv::countNonZero(of_color); pixels > 0)
          message << std::exchange(separator, ", ") << color::kFieldColorNames[c] << " " << pixels;
      }
      message << "): the region is misplaced";
      result.message = message.str();
      result.mask = region;
      return result;
    }
  }
  result.mask = region;

  std::vector<cv::Vec3b> samples;
  for (int v = 0; v < region.rows; ++v)
    for (int u = 0; u < region.cols; ++u)
      if (region(v, u)) samples.push_back(context.frame(v, u));
  std::ostringstream message;
  message << name << registration_tag(result) << ": " << samples.size() << " of " << result.predicted_pixels
          << " predicted pixels " << (result.found_by_carpet ? "within a " : "after a ") << margin_x << "x" << margin_y
          << (result.found_by_carpet ? " px reach" : " px margin") << beyond_note;
  if (samples.size() < options.min_pixels) {
    result.rejection = Rejection::TooFewPixels;
    message << ", fewer than " << options.min_pixels;
    result.message = message.str();
    return result;
  }

  // An object stands up into the light: a goal's faces, and a beacon's sides towards and away from a low sun, are
  // lit by different mixes of the lights (heldout-9's pink band 1.2 m away, the sun on one side and the fill on
  // the other: 38% of it outliers by the MAD). Carpet and lines are flat, one light over them.
  internal::RobustSpread spread =
      surface.kind == SurfaceKind::ObjectPart
          ? internal::robust_spread(samples, options.outlier_sds, options.max_shading_share, options.face_chroma_share)
          : internal::robust_spread(samples, options.outlier_sds, 0.0);
  if (spread.outlier_share > options.max_outlier_share && spread.median[0] <= options.max_censored_luma)
    if (std::optional<internal::RobustSpread> censored = internal::censored_spread(
            samples, options.outlier_sds, color::CameraResponseModel(options.response), options.min_censored_share)) {
      message << "; " << 100 * spread.outlier_share << "% outliers, tested as a surface at black";
      spread = std::move(*censored);
    }
  const double chroma_sd = std::max(spread.sd[1], spread.sd[2]);
  if (chroma_sd > options.max_chroma_sd || spread.outlier_share > options.max_outlier_share) {
    result.rejection = Rejection::TooSpread;
    message << "; too spread for one surface: chroma sd " << chroma_sd << " (at most " << options.max_chroma_sd
            << "), outliers " << 100 * spread.outlier_share << "% (at most " << 100 * options.max_outlier_share << "%)";
    result.message = message.str();
    return result;
  }
  result.rejection = Rejection::None;
  message << "; kept " << spread.inliers.size() << " (chroma sd " << chroma_sd << ")";
  result.message = message.str();
  result.samples = std::move(spread.inliers);
  return result;
}

// Every surface of each of `colors` sampled in the frame, in the structure's order: the structure is rendered
// and the frame classified once for all of them.
std::vector<std::vector<ExtractionResult>> sample_each_surface(const world::FieldStructure& field,
                                                               const world::CameraIntrinsics& intrinsics,
                                                               const BelievedView& view, const color::YccImage& frame,
                                                               std::span<const FieldColor> colors,
                                                               const KnownColors& known,
                                                               const ExtractionOptions& options) {
  assert(options.validation_error().empty());
  if (frame.rows != intrinsics.height || frame.cols != intrinsics.width)
    throw std::invalid_argument("extract_color_samples: frame is " + std::to_string(frame.cols) + "x" +
                                std::to_string(frame.rows) + ", the camera " + std::to_string(intrinsics.width) +
                                "x" + std::to_string(intrinsics.height));
  const world::CameraPose camera = world::camera_pose(view.body, view.head, {}, view.geometry);
  const StructureView predicted = render_structure(field, intrinsics, camera);
  const color::LabelImage classified = known.map ? known.map->apply(frame) : color::LabelImage();
  const internal::KnownColorLabels known_labels = internal::known_color_labels(known.map);
  std::vector<std::vector<ExtractionResult>> results;
  for (FieldColor color : colors) {
    const Context context{field, intrinsics, view, camera, predicted, frame, classified, known_labels,
                          known.fitted_samples, color, options};
    std::vector<ExtractionResult>& of_color = results.emplace_back();
    for (const Surface& surface : surfaces_of_color(field, color)) of_color.push_back(sample_surface(context, surface));
  }
  return results;
}

}  // namespace

ExtractionResult extract_color_samples(const world::FieldStructure& field, const world::CameraIntrinsics& intrinsics,
                                       const BelievedView& view, const color::YccImage& frame, FieldColor color,
                                       const KnownColors& known, const ExtractionOptions& options) {
  std::vector<std::vector<ExtractionResult>> sampled =
      sample_each_surface(field, intrinsics, view, frame, {&color, 1}, known, options);
  std::vector<ExtractionResult>& of_color = sampled.front();
  if (ExtractionResult* taken = most_samples_taken(of_color)) return std::move(*taken);
  const auto largest_rejected = std::max_element(
      of_color.begin(), of_color.end(),
      [](const ExtractionResult& a, const ExtractionResult& b) { return a.silhouette_pixels < b.silhouette_pixels; });
  if (largest_rejected != of_color.end()) return std::move(*largest_rejected);
  ExtractionResult nothing;
  nothing.message = std::string("the structure has no surface of color ") + std::string(color::name_of(color));
  return nothing;
}

ExtractionResult* most_samples_taken(std::span<ExtractionResult> results) {
  ExtractionResult* best = nullptr;
  for (ExtractionResult& result : results)
    if (result.ok() && (!best || result.samples.size() > best->samples.size())) best = &result;
  return best;
}

std::vector<std::vector<ExtractionResult>> extract_each_surface(const world::FieldStructure& field,
                                                                const world::CameraIntrinsics& intrinsics,
                                                                const BelievedView& view, const color::YccImage& frame,
                                                                std::span<const FieldColor> colors,
                                                                const KnownColors& known,
                                                                const ExtractionOptions& options) {
  std::vector<std::vector<ExtractionResult>> results =
      sample_each_surface(field, intrinsics, view, frame, colors, known, options);
  for (std::vector<ExtractionResult>& of_color : results)
    std::erase_if(of_color, [](const ExtractionResult& result) { return result.silhouette_pixels == 0; });
  return results;
}

}  // namespace autocolor::learning
