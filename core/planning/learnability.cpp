#include "core/planning/learnability.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>

namespace autocolor::planning {

using world::FieldObject;
using world::ObjectKind;

std::string ViewOptions::validation_error() const {
  if (head_pans_rad.empty()) return "head_pans_rad: at least one head pan is needed";
  if (!(min_tilt_rad <= max_tilt_rad)) return "min_tilt_rad must not exceed max_tilt_rad";
  if (!(min_range_mm >= 0 && min_range_mm < max_range_mm)) return "range: need 0 <= min_range_mm < max_range_mm";
  if (!(min_inside_share > 0 && min_inside_share <= 1)) return "min_inside_share must lie in (0, 1]";
  if (!(min_area_px >= 0)) return "min_area_px must not be negative";
  if (!(erosion_px >= 0 && min_eroded_area_px >= 0)) return "erosion_px and min_eroded_area_px must not be negative";
  if (!(max_hidden_share >= 0 && max_hidden_share < 1)) return "max_hidden_share must lie in [0, 1)";
  if (!(anchor_search_px >= 0 && look_position_error_mm >= 0))
    return "anchor_search_px and look_position_error_mm must not be negative";
  return {};
}

namespace {

constexpr double kTouchToleranceMm = 1.0;

bool touches(const world::ColorBand& a, const world::ColorBand& b) {
  return std::abs(a.top_mm - b.bottom_mm) <= kTouchToleranceMm || std::abs(b.top_mm - a.bottom_mm) <= kTouchToleranceMm;
}

// Where the sight line camera_xy + t·along (t in [0, 1]) crosses the object's footprint on the carpet: a disc
// for a beacon or the ball, the rotated rectangle of a goal or a robot. Nothing when it misses.
std::optional<std::pair<double, double>> footprint_crossing(const FieldObject& object, const Eigen::Vector2d& camera_xy,
                                                            const Eigen::Vector2d& along) {
  const Eigen::Vector2d from = camera_xy - object.position;
  double t_in = 0, t_out = 1;
  if (object.kind == ObjectKind::Goal || object.kind == ObjectKind::Robot) {
    const Eigen::Vector2d facing(std::cos(object.facing_rad), std::sin(object.facing_rad));
    const Eigen::Vector2d side(-facing.y(), facing.x());
    // Slabs along the rectangle's two axes.
    for (const auto& [axis, half] : {std::pair{facing, 0.5 * object.depth_mm}, std::pair{side, 0.5 * object.width_mm}}) {
      const double start = from.dot(axis), rate = along.dot(axis);
      if (std::abs(rate) < 1e-12) {
        if (std::abs(start) > half) return std::nullopt;
        continue;
      }
      const double a = (-half - start) / rate, b = (half - start) / rate;
      t_in = std::max(t_in, std::min(a, b));
      t_out = std::min(t_out, std::max(a, b));
    }
  } else {
    const double a = along.squaredNorm(), b = 2 * from.dot(along), c = from.squaredNorm() - object.radius_mm * object.radius_mm;
    const double discriminant = b * b - 4 * a * c;
    if (a < 1e-12 || discriminant < 0) return std::nullopt;
    t_in = std::max(t_in, (-b - std::sqrt(discriminant)) / (2 * a));
    t_out = std::min(t_out, (-b + std::sqrt(discriminant)) / (2 * a));
  }
  if (t_in >= t_out) return std::nullopt;
  return std::pair{t_in, t_out};
}

// Points whose projections bound the band's silhouette.
std::vector<Eigen::Vector3d> band_outline(const FieldObject& object, const world::ColorBand& band,
                                          const Eigen::Vector2d& camera_xy) {
  std::vector<Eigen::Vector3d> points;
  const auto add = [&points, &band](const Eigen::Vector2d& xy) {
    points.emplace_back(xy.x(), xy.y(), band.bottom_mm);
    points.emplace_back(xy.x(), xy.y(), band.top_mm);
  };
  if (object.kind == ObjectKind::Goal || object.kind == ObjectKind::Robot) {
    const Eigen::Vector2d facing(std::cos(object.facing_rad), std::sin(object.facing_rad));
    const Eigen::Vector2d across(-facing.y(), facing.x());
    for (double f : {-0.5, 0.5})
      for (double a : {-0.5, 0.5}) add(object.position + f * object.depth_mm * facing + a * object.width_mm * across);
  } else {
    // A vertical cylinder: its left and right silhouette edges and its nearest line.
    Eigen::Vector2d towards_camera = camera_xy - object.position;
    const double distance = towards_camera.norm();
    towards_camera = distance > 1e-9 ? Eigen::Vector2d(towards_camera / distance) : Eigen::Vector2d::UnitX();
    const Eigen::Vector2d across(-towards_camera.y(), towards_camera.x());
    add(object.position + object.radius_mm * across);
    add(object.position - object.radius_mm * across);
    add(object.position + object.radius_mm * towards_camera);
  }
  return points;
}

// The share of the band's height that other objects hide along one sight line from the camera (at
// `camera_height_mm`) to `target`, a point of the band's near surface. Everything stands on the carpet, so an
// occluder the line crosses hides the band from its bottom up to where the line from the camera over the
// occluder's top meets the band: z* = h + (top − h) / t at the crossing t where the line is lowest over it
// (its far side when the occluder is lower than the camera, its near side when taller).
double hidden_height_share(const world::FieldStructure& field, int object, const world::ColorBand& band,
                           const Eigen::Vector2d& camera_xy, double camera_height_mm, const Eigen::Vector2d& target) {
  const Eigen::Vector2d along = target - camera_xy;
  if (along.squaredNorm() < 1e-9) return 0;
  double hidden_up_to = band.bottom_mm;
  for (int other = 0; other < static_cast<int>(field.objects.size()); ++other) {
    if (other == object) continue;
    const FieldObject& occluder = field.objects[static_cast<std::size_t>(other)];
    const auto crossing = footprint_crossing(occluder, camera_xy, along);
    if (!crossing || crossing->first >= 1 - 1e-9) continue;
    const double rise = occluder.top_mm() - camera_height_mm;
    const double t = rise < 0 ? crossing->second : std::max(crossing->first, 1e-6);
    hidden_up_to = std::max(hidden_up_to, camera_height_mm + rise / t);
  }
  return std::clamp((hidden_up_to - band.bottom_mm) / (band.top_mm - band.bottom_mm), 0.0, 1.0);
}

// Half the width the object shows across the line of sight `across` (a unit vector).
double silhouette_half_width(const FieldObject& object, const Eigen::Vector2d& across) {
  if (object.kind != ObjectKind::Goal && object.kind != ObjectKind::Robot) return object.radius_mm;
  const Eigen::Vector2d facing(std::cos(object.facing_rad), std::sin(object.facing_rad));
  const Eigen::Vector2d side(-facing.y(), facing.x());
  return 0.5 * object.depth_mm * std::abs(facing.dot(across)) + 0.5 * object.width_mm * std::abs(side.dot(across));
}

// The share of the band's silhouette other objects hide, over sight lines spread across its width, as the share
// the learner would find hidden (it rejects more than learning::ExtractionOptions::max_occluded_share).
double hidden_share(const world::FieldStructure& field, int object, const world::ColorBand& band,
                    const world::CameraPose& camera) {
  constexpr int kSightLines = 36;
  const FieldObject& target = field.objects[static_cast<std::size_t>(object)];
  const Eigen::Vector2d camera_xy = camera.position.head<2>();
  const Eigen::Vector2d towards = target.position - camera_xy;
  if (towards.squaredNorm() < 1e-9) return 0;
  const Eigen::Vector2d across = Eigen::Vector2d(-towards.y(), towards.x()).normalized();
  const double half_width = silhouette_half_width(target, across);
  double hidden = 0, weight = 0;
  for (int i = 0; i < kSightLines; ++i) {
    // Each line ends where it meets the object's near surface, not at its axis, and counts as many pixels as
    // the band's height spans there (∝ 1 / distance): seen aslant, a goal's near corner fills more of the image
    // than its far side.
    const double offset = half_width * (2.0 * (i + 0.5) / kSightLines - 1.0);
    const Eigen::Vector2d on_axis = target.position + offset * across;
    const auto surface = footprint_crossing(target, camera_xy, on_axis - camera_xy);
    const Eigen::Vector2d seen = surface ? Eigen::Vector2d(camera_xy + surface->first * (on_axis - camera_xy)) : on_axis;
    const double pixels = 1.0 / std::max(1.0, (seen - camera_xy).norm());
    hidden += pixels * hidden_height_share(field, object, band, camera_xy, camera.position.z(), seen);
    weight += pixels;
  }
  return hidden / weight;
}

// Whether another band of the object, of another color, touches this one: learning it needs that band as anchor.
bool has_touching_band(const FieldObject& object, int band) {
  const world::ColorBand& target = object.bands.at(static_cast<std::size_t>(band));
  return std::any_of(object.bands.begin(), object.bands.end(), [&target](const world::ColorBand& other) {
    return other.color != target.color && touches(target, other);
  });
}

}  // namespace

bool band_offers_color(const FieldObject& object, int band, ColorSet known) {
  const world::ColorBand& target = object.bands.at(static_cast<std::size_t>(band));
  for (int other = 0; other < static_cast<int>(object.bands.size()); ++other) {
    if (other == band) continue;
    const world::ColorBand& neighbour = object.bands[static_cast<std::size_t>(other)];
    if (touches(target, neighbour) && neighbour.color != target.color && !known.contains(neighbour.color)) return false;
  }
  const bool lowest_band = std::all_of(object.bands.begin(), object.bands.end(), [&target](const world::ColorBand& b) {
    return b.bottom_mm >= target.bottom_mm;
  });
  if (object.kind == ObjectKind::Beacon && lowest_band && target.bottom_mm > kTouchToleranceMm &&
      !known.contains(FieldColor::White))
    return false;  // the white pole below it
  return true;
}

BandView view_band(const world::FieldStructure& field, int object, int band, const world::Pose2D& body,
                   double pan_rad, const ViewOptions& options) {
  const FieldObject& target = field.objects.at(static_cast<std::size_t>(object));
  const world::ColorBand& colored = target.bands.at(static_cast<std::size_t>(band));
  BandView view;
  view.object = object;
  view.band = band;

  // Tilt the head so the band's middle sits on the optical axis, within the head's range.
  const world::CameraPose level = world::camera_pose(body, {pan_rad, 0}, {}, options.head_geometry);
  const Eigen::Vector2d level_xy = level.position.head<2>();
  const double height_above_camera = 0.5 * (colored.bottom_mm + colored.top_mm) - level.position.z();
  const double tilt = std::clamp(std::atan2(height_above_camera, (target.position - level_xy).norm()),
                                 options.min_tilt_rad, options.max_tilt_rad);
  view.head = {pan_rad, tilt};
  const world::CameraPose camera = world::camera_pose(body, view.head, {}, options.head_geometry);
  const Eigen::Vector2d camera_xy = camera.position.head<2>();
  view.range_mm = (target.position - camera_xy).norm();

  double u_min = INFINITY, u_max = -INFINITY, v_min = INFINITY, v_max = -INFINITY;
  for (const Eigen::Vector3d& point : band_outline(target, colored, camera_xy)) {
    const auto pixel = world::project(options.intrinsics, camera, point);
    if (!pixel) return view;  // partly behind the camera: not in view
    u_min = std::min(u_min, pixel->x());
    u_max = std::max(u_max, pixel->x());
    v_min = std::min(v_min, pixel->y());
    v_max = std::max(v_max, pixel->y());
  }
  view.box_min_px = {u_min, v_min};
  view.box_max_px = {u_max, v_max};
  const double box_area = (u_max - u_min) * (v_max - v_min);
  const double inside_width = std::max(0.0, std::min(u_max, double(options.intrinsics.width)) - std::max(u_min, 0.0));
  const double inside_height =
      std::max(0.0, std::min(v_max, double(options.intrinsics.height)) - std::max(v_min, 0.0));
  view.area_px = inside_width * inside_height;
  view.eroded_area_px = std::max(0.0, inside_width - 2 * options.erosion_px) *
                        std::max(0.0, inside_height - 2 * options.erosion_px);
  view.inside_share = box_area > 0 ? view.area_px / box_area : 0;
  view.hidden_share = hidden_share(field, object, colored, camera);
  view.occluded = view.hidden_share > options.max_hidden_share;
  if (has_touching_band(target, band) && view.range_mm > 0)
    view.anchor_reachable = options.intrinsics.fx() * options.look_position_error_mm / view.range_mm <=
                            options.anchor_search_px + (u_max - u_min);
  view.usable = view.range_mm >= options.min_range_mm && view.range_mm <= options.max_range_mm &&
                view.inside_share >= options.min_inside_share && view.area_px >= options.min_area_px &&
                view.eroded_area_px >= options.min_eroded_area_px &&
                !view.occluded && view.anchor_reachable;
  return view;
}

std::vector<BandView> usable_views(const world::FieldStructure& field, FieldColor color, const world::Pose2D& body,
                                   const ViewOptions& options) {
  std::vector<BandView> views;
  for (int object = 0; object < static_cast<int>(field.objects.size()); ++object) {
    const FieldObject& candidate = field.objects[static_cast<std::size_t>(object)];
    for (int band = 0; band < static_cast<int>(candidate.bands.size()); ++band) {
      if (candidate.bands[static_cast<std::size_t>(band)].color != color) continue;
      for (double pan : options.head_pans_rad) {
        BandView view = view_band(field, object, band, body, pan, options);
        if (view.usable) views.push_back(view);
      }
    }
  }
  return views;
}

std::optional<BandView> best_learnable_view(const world::FieldStructure& field, FieldColor color, ColorSet known,
                                            const world::Pose2D& body, const ViewOptions& options) {
  std::optional<BandView> best;
  for (const BandView& view : usable_views(field, color, body, options)) {
    if (!band_offers_color(field.objects[static_cast<std::size_t>(view.object)], view.band, known)) continue;
    if (!best || view.area_px > best->area_px) best = view;
  }
  return best;
}

}  // namespace autocolor::planning
