#include "core/vision/objects.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "core/vision/object_ranging.hpp"

namespace autocolor::vision {

using color::FieldColor;
using color::label_of;

namespace {

int count_label(const color::LabelImage& labels, const cv::Rect& box, color::Label label) {
  int count = 0;
  for (int y = box.y; y < box.y + box.height; ++y) {
    const std::uint8_t* row = labels.ptr<std::uint8_t>(y);
    for (int x = box.x; x < box.x + box.width; ++x) count += row[x] == label;
  }
  return count;
}

ColorCoverage box_coverage(const color::LabelImage& labels, const Region& region, FieldColor color) {
  const cv::Rect box = region.box();
  return {color, box, count_label(labels, box, label_of(color)), box.area()};
}

ColorCoverage row_coverage(const RegionExtractor& regions, const color::LabelImage& labels, const Region& region,
                           FieldColor color) {
  const RowCount rows = count_region_rows(regions.runs(), region, labels);
  return {color, region.box(), rows.labelled, rows.labelled + rows.unlabelled};
}

// Where the top and bottom edges of `label` cross the columns around `u` within `box` (continuous rows: the
// top edge at the first labelled row, the bottom one below the last), averaged over the columns that have the
// label. A face seen away from the image centre has sloping edges, so its box's extreme rows lie at its corners,
// not in the column the range is taken along: ranging from them shortens the range by up to a row or two.
struct ColumnEdges {
  double top = 0, bottom = 0;
  bool top_in_view = false, bottom_in_view = false;
  bool found = false;
};

ColumnEdges column_edges(const color::LabelImage& labels, const cv::Rect& box, color::Label label, double u,
                         int half_width) {
  const int centre = std::clamp(static_cast<int>(std::floor(u)), box.x, box.x + box.width - 1);
  double top_sum = 0, bottom_sum = 0;
  int columns = 0;
  bool top_in_view = true, bottom_in_view = true;
  for (int x = std::max(box.x, centre - half_width); x <= std::min(box.x + box.width - 1, centre + half_width); ++x) {
    int top = -1, bottom = -1;
    for (int y = box.y; y < box.y + box.height; ++y) {
      if (labels(y, x) != label) continue;
      if (top < 0) top = y;
      bottom = y;
    }
    if (top < 0) continue;
    top_in_view = top_in_view && top > 0;
    bottom_in_view = bottom_in_view && bottom < labels.rows - 1;
    top_sum += top;
    bottom_sum += bottom + 1;
    ++columns;
  }
  if (columns == 0) return {};
  return {top_sum / columns, bottom_sum / columns, top_in_view, bottom_in_view, true};
}

double fill_ratio(const Region& region) {
  return static_cast<double>(region.pixel_count) / (static_cast<double>(region.width()) * region.height());
}

// 1 when observed equals expected, falling to 0 at a factor of `max_mismatch` either way.
double size_score(double observed, double expected, double max_mismatch) {
  if (!(observed > 0) || !(expected > 0)) return 0;
  return std::max(0.0, 1.0 - std::abs(std::log(observed / expected)) / std::log(max_mismatch));
}

constexpr double kRectangleFill = 0.9;                    // a band or a goal face fills nearly its box
constexpr double kDiscFill = std::numbers::pi / 4;         // a ball's disc in its box
constexpr double kClippedConfidence = 0.7;                 // part of the object is out of view
constexpr double kMaxDiscFill = 0.9;
constexpr int kSmallestRoundDiameter = 6;                  // pixels
constexpr int kEdgeColumnsHalfWidth = 2;                   // a goal's edges are read in 5 columns about its centroid

// What may lie between a thing's region and the carpet below it, and what counts as the carpet.
enum class Contact {
  ShadowThenCarpet,  // unlabelled rows (its shadow: carpet too dark for green), then green or a white line
  LineThenGreen,     // unlabelled or white rows (the line it stands on), then green
};

// Whether the carpet lies below `region` in at least half its columns, as for a thing on the floor, with up to
// `gap_rows` rows between them as `contact` allows.
bool carpet_below(const color::LabelImage& labels, const Region& region, int gap_rows, Contact contact) {
  const int below = region.max_y + 1;
  if (below >= labels.rows) return true;  // the contact is out of view: nothing to check
  const auto green = label_of(FieldColor::Green), white = label_of(FieldColor::White);
  const bool white_is_gap = contact == Contact::LineThenGreen;
  const int last = std::min(labels.rows - 1, below + gap_rows);
  int carpet = 0;
  for (int x = region.min_x; x <= region.max_x; ++x) {
    int y = below;
    while (y < last && (labels(y, x) == color::kUnknownLabel || (white_is_gap && labels(y, x) == white))) ++y;
    carpet += labels(y, x) == green || (!white_is_gap && labels(y, x) == white);
  }
  return 2 * carpet >= region.width();
}

// Whether an object of another known color stands in front of one side of a goal's region: in a column just
// beside that side its color covers at least half the region's rows and reaches below the region's bottom, as
// an object nearer on the carpet does (the farther of two goals side by side in view is the one hidden).
bool hidden_at_side(const color::LabelImage& labels, const Region& region, FieldColor own) {
  const auto other_object = [&labels, own](int v, int u) {
    const color::Label label = labels(v, u);
    return label < color::kFieldColorCount && label != label_of(FieldColor::Green) &&
           label != label_of(FieldColor::White) && label != label_of(own);
  };
  constexpr int kReach = 2;  // pixels: an edge pixel between the two may be unlabelled
  for (int step = 1; step <= kReach; ++step)
    for (int u : {region.min_x - step, region.max_x + step}) {
      if (u < 0 || u >= labels.cols) continue;
      int covered = 0;
      for (int v = region.min_y; v <= region.max_y; ++v) covered += other_object(v, u);
      bool reaches_below = false;
      for (int v = region.max_y + 1; v <= std::min(region.max_y + kReach, labels.rows - 1); ++v)
        reaches_below = reaches_below || other_object(v, u);
      if (2 * covered >= region.height() && reaches_below) return true;
    }
  return false;
}

}  // namespace

ObjectRecognizer::ObjectRecognizer(world::FieldStructure structure, world::CameraIntrinsics intrinsics,
                                   RecognitionOptions options, world::HeadGeometry head_geometry)
    : structure_(std::move(structure)), intrinsics_(intrinsics), options_(options), head_geometry_(head_geometry) {
  for (auto& row : beacon_) row.fill(-1);
  goal_.fill(-1);
  for (std::size_t i = 0; i < structure_.objects.size(); ++i) {
    const world::FieldObject& object = structure_.objects[i];
    const int index = static_cast<int>(i);
    if (object.kind == world::ObjectKind::Beacon && object.bands.size() == 2)
      beacon_[label_of(object.bands[0].color)][label_of(object.bands[1].color)] = index;
    else if (object.kind == world::ObjectKind::Goal && !object.bands.empty())
      goal_[label_of(object.bands[0].color)] = index;
    else if (object.kind == world::ObjectKind::Ball && ball_ < 0)
      ball_ = index;
  }
  for (auto& list : candidates_) list.reserve(options_.max_candidates_per_color);
  max_distance_mm_ = std::hypot(structure_.carpet_length_mm, structure_.carpet_width_mm);
}

FrameObjects ObjectRecognizer::make_output() const {
  FrameObjects out;
  out.detections.reserve(structure_.objects.size());
  out.line_points.reserve(options_.max_line_points);
  out.carpet.rows.reserve(static_cast<std::size_t>(intrinsics_.height));
  return out;
}

void ObjectRecognizer::recognize(const RegionExtractor& regions, const color::LabelImage& labels,
                                 const world::HeadAngles& head, FrameObjects& out) {
  out.detections.clear();
  out.line_points.clear();
  camera_ = world::camera_pose({}, head, {}, head_geometry_);
  collect_candidates(regions.regions());
  find_beacons(regions.regions(), labels, out);
  find_goals(regions, labels, out);
  find_ball(regions.regions(), labels, out);
  find_carpet(regions, labels, out);
  find_line_points(labels, out);
}

void ObjectRecognizer::collect_candidates(std::span<const Region> regions) {
  for (auto& list : candidates_) list.clear();
  const int min_pixels = std::min({options_.min_band_pixels, options_.min_goal_pixels, options_.min_ball_pixels});
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const Region& region = regions[i];
    if (region.label >= color::kFieldColorCount || region.pixel_count < min_pixels) continue;
    const auto color = static_cast<FieldColor>(region.label);
    if (color == FieldColor::Green || color == FieldColor::White) continue;
    auto& list = candidates_[region.label];
    if (list.size() < options_.max_candidates_per_color) list.push_back({static_cast<std::int32_t>(i), false});
  }
}

bool ObjectRecognizer::stands_on_pole(const color::LabelImage& labels, const Region& region) const {
  const int below = region.max_y + 1;
  if (below >= intrinsics_.height) return false;
  const auto white = label_of(FieldColor::White);
  const int margin = std::max(2, region.width() / 2);
  int inside = 0, outside = 0, outside_span = 0;
  for (int x = std::max(0, region.min_x - margin); x <= std::min(intrinsics_.width - 1, region.max_x + margin); ++x) {
    const bool is_white = labels(below, x) == white;
    if (x >= region.min_x && x <= region.max_x) {
      inside += is_white;
    } else {
      outside += is_white;
      ++outside_span;
    }
  }
  // A pole is white under the band and nowhere beside it; a line under a goal runs on past its sides.
  return 2 * inside >= region.width() && 4 * outside < std::max(outside_span, 1);
}

bool ObjectRecognizer::stands_on_goal_line(const color::LabelImage& labels, const Region& region,
                                          double distance_mm) const {
  // The line's rows at that range (a row spans D² / (f·h) mm of carpet), two of slack, then green. Floor off the
  // field that the map calls white (gray, under tungsten light) is much wider than a line at any range.
  const double line_rows =
      structure_.line_width_mm * intrinsics_.fy() * camera_.position.z() / (distance_mm * distance_mm);
  return carpet_below(labels, region, static_cast<int>(std::ceil(line_rows)) + 2, Contact::LineThenGreen);
}

bool ObjectRecognizer::borders_pink(std::span<const Region> regions, const Region& region) const {
  for (const Candidate& pink : candidates_[label_of(FieldColor::Pink)]) {
    const Region& p = regions[static_cast<std::size_t>(pink.region)];
    const bool columns_overlap = p.min_x <= region.max_x && region.min_x <= p.max_x;
    const bool rows_touch = p.max_y + 2 >= region.min_y && region.max_y + 2 >= p.min_y;
    if (columns_overlap && rows_touch) return true;
  }
  return false;
}

bool ObjectRecognizer::touches_border(const Region& region) const {
  return region.min_x == 0 || region.min_y == 0 || region.max_x == intrinsics_.width - 1 ||
         region.max_y == intrinsics_.height - 1;
}

bool ObjectRecognizer::touches_side(const Region& region) const {
  return region.min_x == 0 || region.max_x == intrinsics_.width - 1;
}

double ObjectRecognizer::camera_height_tolerance(double distance_mm) const {
  return options_.camera_height_tolerance_mm + options_.camera_height_tolerance_per_mm * distance_mm;
}

void ObjectRecognizer::find_beacons(std::span<const Region> regions, const color::LabelImage& labels,
                                    FrameObjects& out) {
  struct Best {
    Detection detection;
    Candidate* pink = nullptr;
    Candidate* other = nullptr;
  };
  std::array<Best, 4> best{};  // by (other color, pink on top)
  const auto pink_label = label_of(FieldColor::Pink);
  for (Candidate& pink : candidates_[pink_label]) {
    const Region& p = regions[static_cast<std::size_t>(pink.region)];
    if (p.pixel_count < options_.min_band_pixels || fill_ratio(p) < options_.min_fill_ratio) continue;
    for (FieldColor other_color : {FieldColor::Yellow, FieldColor::Blue}) {
      for (Candidate& other : candidates_[label_of(other_color)]) {
        const Region& o = regions[static_cast<std::size_t>(other.region)];
        if (o.pixel_count < options_.min_band_pixels || fill_ratio(o) < options_.min_fill_ratio) continue;
        const bool pink_on_top = p.centroid_y < o.centroid_y;
        const Region& upper = pink_on_top ? p : o;
        const Region& lower = pink_on_top ? o : p;
        // Stacked bands: columns overlap, widths alike, the lower band starts where the upper one ends.
        const int overlap = std::min(p.max_x, o.max_x) - std::max(p.min_x, o.min_x) + 1;
        const int narrower = std::min(p.width(), o.width()), wider = std::max(p.width(), o.width());
        if (overlap < (narrower + 1) / 2 || wider > options_.max_band_width_ratio * narrower) continue;
        const int gap = lower.min_y - upper.max_y - 1;
        if (gap < -1 || gap > std::max(2, narrower / 2)) continue;
        const FieldColor bottom_color = pink_on_top ? other_color : FieldColor::Pink;
        const FieldColor top_color = pink_on_top ? FieldColor::Pink : other_color;
        const int object_index = beacon_[label_of(bottom_color)][label_of(top_color)];
        if (object_index < 0) continue;
        const world::FieldObject& beacon = structure_.objects[static_cast<std::size_t>(object_index)];

        std::array<HeightEdge, 3> edges{};
        std::size_t edge_count = 0;
        edges[edge_count++] = {0.5 * (upper.max_y + 1 + lower.min_y), beacon.bands[0].top_mm};
        if (lower.max_y < intrinsics_.height - 1) edges[edge_count++] = {lower.max_y + 1.0, beacon.bands[0].bottom_mm};
        if (upper.min_y > 0) edges[edge_count++] = {static_cast<double>(upper.min_y), beacon.bands[1].top_mm};
        const double u = (p.centroid_x * p.pixel_count + o.centroid_x * o.pixel_count) /
                             (p.pixel_count + o.pixel_count) + 0.5;
        const auto ranging = range_from_edges(intrinsics_, camera_, u, std::span(edges.data(), edge_count));
        if (!ranging || ranging->distance_mm > max_distance_mm_) continue;
        const double height_error = std::abs(ranging->camera_height_mm - camera_.position.z());
        const double tolerance = camera_height_tolerance(ranging->distance_mm);
        if (edge_count >= 2 && height_error > tolerance) continue;
        const bool clipped = touches_border(p) || touches_border(o);
        const double expected_width = intrinsics_.fx() * 2 * beacon.radius_mm / ranging->distance_mm;
        const double width_fit = size_score(0.5 * (p.width() + o.width()), expected_width, options_.max_size_mismatch);
        if (width_fit <= 0 && !clipped) continue;

        Detection detection;
        detection.object_index = object_index;
        detection.kind = world::ObjectKind::Beacon;
        detection.box = upper.box() | lower.box();
        detection.bands[0] = box_coverage(labels, lower, bottom_color);
        detection.bands[1] = box_coverage(labels, upper, top_color);
        detection.band_count = 2;
        detection.clipped = clipped;
        detection.cut_at_side = touches_side(p) || touches_side(o);
        detection.measurement = body_range_bearing(*ranging, beacon.radius_mm);
        const double measured_height = beacon.bands[1].top_mm - beacon.bands[0].bottom_mm;
        detection.range_sd_mm = range_error_per_pixel(intrinsics_, ranging->distance_mm, measured_height);
        const double fill_fit = std::min(1.0, std::min(fill_ratio(p), fill_ratio(o)) / kRectangleFill);
        const double geometry_fit = edge_count >= 2 ? 1.0 - 0.5 * height_error / tolerance : 0.5;
        detection.confidence = fill_fit * geometry_fit * (clipped ? kClippedConfidence : std::max(width_fit, 0.1));

        Best& slot = best[(other_color == FieldColor::Blue ? 2 : 0) + (pink_on_top ? 1 : 0)];
        const int pixels = p.pixel_count + o.pixel_count;
        const int best_pixels = slot.pink ? regions[static_cast<std::size_t>(slot.pink->region)].pixel_count +
                                                regions[static_cast<std::size_t>(slot.other->region)].pixel_count
                                          : 0;
        if (!slot.pink || detection.confidence * pixels > slot.detection.confidence * best_pixels)
          slot = {detection, &pink, &other};
      }
    }
  }
  for (Best& slot : best) {
    if (!slot.pink) continue;
    slot.pink->used = slot.other->used = true;
    out.detections.push_back(slot.detection);
  }
}

void ObjectRecognizer::find_goals(const RegionExtractor& extracted, const color::LabelImage& labels,
                                  FrameObjects& out) {
  const std::span<const Region> regions = extracted.regions();
  for (FieldColor color : {FieldColor::Yellow, FieldColor::Blue}) {
    const int object_index = goal_[label_of(color)];
    if (object_index < 0) continue;
    const world::FieldObject& goal = structure_.objects[static_cast<std::size_t>(object_index)];
    Detection best;
    int best_pixels = 0;
    for (const Candidate& candidate : candidates_[label_of(color)]) {
      const Region& region = regions[static_cast<std::size_t>(candidate.region)];
      if (candidate.used || region.pixel_count < options_.min_goal_pixels || region.pixel_count <= best_pixels ||
          fill_ratio(region) < options_.min_fill_ratio)
        continue;
      const double u = region.centroid_x + 0.5;
      const ColumnEdges column = column_edges(labels, region.box(), label_of(color), u, kEdgeColumnsHalfWidth);
      std::array<HeightEdge, 2> edges{};
      std::size_t edge_count = 0;
      if (column.found) {
        if (column.bottom_in_view) edges[edge_count++] = {column.bottom, 0.0};
        if (column.top_in_view) edges[edge_count++] = {column.top, goal.height_mm};
      }
      const auto ranging = range_from_edges(intrinsics_, camera_, u, std::span(edges.data(), edge_count));
      if (!ranging || ranging->distance_mm > max_distance_mm_) continue;
      const double height_error = std::abs(ranging->camera_height_mm - camera_.position.z());
      const double tolerance = camera_height_tolerance(ranging->distance_mm);
      if (edge_count >= 2 && height_error > tolerance) continue;
      if (edge_count == 1) {
        // Cut at the top (bottom), the part in view still lies below the goal's top (above the carpet) at the
        // range its one edge gives. A taller thing off the field in goal colors (a table under tungsten light)
        // fails this; without it, it passed for a goal whose top is out of view.
        const double cut_row = column.bottom_in_view ? column.top : column.bottom;
        const double reached = camera_.position.z() +
                               ranging->distance_mm * ray_elevation_tan(intrinsics_, camera_, u, cut_row);
        if (reached > goal.height_mm + tolerance || reached < -tolerance) continue;
      }
      if (stands_on_pole(labels, region) || borders_pink(regions, region)) continue;  // a beacon's band
      if (!stands_on_goal_line(labels, region, ranging->distance_mm)) continue;
      // Seen from any side the goal is no wider than its diagonal.
      const double widest = intrinsics_.fx() * std::hypot(goal.width_mm, goal.depth_mm) / ranging->distance_mm;
      if (region.width() > options_.max_size_mismatch * widest) continue;
      const bool clipped = touches_border(region);
      best = {};
      best.object_index = object_index;
      best.kind = world::ObjectKind::Goal;
      best.box = region.box();
      best.bands[0] = row_coverage(extracted, labels, region, color);
      best.band_count = 1;
      best.clipped = clipped;
      best.cut_at_side = touches_side(region);
      best.hidden_at_side = hidden_at_side(labels, region, color);
      best.measurement = body_range_bearing(*ranging, 0.5 * goal.depth_mm);
      best.range_sd_mm = range_error_per_pixel(intrinsics_, ranging->distance_mm, goal.height_mm);
      const double fill_fit = std::min(1.0, fill_ratio(region) / kRectangleFill);
      const double geometry_fit = edge_count >= 2 ? 1.0 - 0.5 * height_error / tolerance : 0.5;
      best.confidence = fill_fit * geometry_fit * (clipped ? kClippedConfidence : 1.0);
      best_pixels = region.pixel_count;
    }
    if (best_pixels > 0) out.detections.push_back(best);
  }
}

void ObjectRecognizer::find_ball(std::span<const Region> regions, const color::LabelImage& labels,
                                 FrameObjects& out) {
  if (ball_ < 0) return;
  const world::FieldObject& ball = structure_.objects[static_cast<std::size_t>(ball_)];
  Detection best;
  int best_pixels = 0;
  for (const Candidate& candidate : candidates_[label_of(FieldColor::Orange)]) {
    const Region& region = regions[static_cast<std::size_t>(candidate.region)];
    if (region.pixel_count < options_.min_ball_pixels || region.pixel_count <= best_pixels) continue;
    const bool clipped = touches_border(region);
    const double aspect = static_cast<double>(region.width()) / region.height();
    // A disc fills π/4 of its box; only a few pixels across can it look square.
    const bool square = std::max(region.width(), region.height()) >= kSmallestRoundDiameter &&
                        fill_ratio(region) > kMaxDiscFill;
    if (!clipped && (size_score(aspect, 1.0, options_.max_size_mismatch) <= 0 ||
                     fill_ratio(region) < options_.min_fill_ratio || square))
      continue;
    // The disc's centre is the ball's centre, which rests one radius above the carpet.
    const auto centre = world::intersect_plane(intrinsics_, camera_, region.centroid_x + 0.5, region.centroid_y + 0.5,
                                               ball.radius_mm);
    if (!centre) continue;  // above the horizon: not a ball on the carpet
    const double distance = (*centre - camera_.position).norm();
    // The ball's own shadow lies right under it and no map labels it green: up to its height of it.
    if (distance > max_distance_mm_ || !carpet_below(labels, region, region.height(), Contact::ShadowThenCarpet))
      continue;
    const double expected_diameter = intrinsics_.fx() * 2 * ball.radius_mm / distance;
    const double size_fit = size_score(std::max(region.width(), region.height()), expected_diameter,
                                       options_.max_size_mismatch);
    if (size_fit <= 0 && !clipped) continue;
    best = {};
    best.object_index = ball_;
    best.kind = world::ObjectKind::Ball;
    best.box = region.box();
    best.bands[0] = box_coverage(labels, region, FieldColor::Orange);
    best.band_count = 1;
    best.clipped = clipped;
    best.cut_at_side = touches_side(region);
    best.measurement = world::range_bearing({}, centre->head<2>());
    // Ground contact: one row moves the centre by about D² / (f · camera height above the centre).
    best.range_sd_mm = range_error_per_pixel(intrinsics_, centre->head<2>().norm(),
                                             std::max(camera_.position.z() - ball.radius_mm, 1.0));
    const double fill_fit = std::min(1.0, fill_ratio(region) / kDiscFill);
    best.confidence = fill_fit * (clipped ? kClippedConfidence : std::max(size_fit, 0.1));
    best_pixels = region.pixel_count;
  }
  if (best_pixels > 0) out.detections.push_back(best);
}

void ObjectRecognizer::find_carpet(const RegionExtractor& regions, const color::LabelImage& labels,
                                   FrameObjects& out) const {
  CarpetObservation& carpet = out.carpet;
  carpet.pixels = 0;
  carpet.counted = {};
  carpet.box = {};
  carpet.rows.clear();
  const auto green = label_of(FieldColor::Green);
  const Region* largest = nullptr;
  for (const Region& region : regions.regions()) {
    if (region.label != green) continue;
    carpet.pixels += region.pixel_count;
    if (!largest || region.pixel_count > largest->pixel_count) largest = &region;
  }
  if (!largest) return;
  carpet.box = largest->box();
  carpet.counted = count_region_rows(regions.runs(), *largest, labels, &carpet.rows);
}

void ObjectRecognizer::find_line_points(const color::LabelImage& labels, FrameObjects& out) const {
  const auto green = label_of(FieldColor::Green), white = label_of(FieldColor::White);
  for (int u = options_.line_scan_step / 2; u < intrinsics_.width; u += options_.line_scan_step) {
    // Bottom to top: a run of white with green right below and right above is a painted line crossing.
    int white_start = -1;  // lowest white row of the current run, -1 when not inside one after green
    bool after_green = false;
    for (int v = intrinsics_.height - 1; v >= 0; --v) {
      const std::uint8_t label = labels(v, u);
      if (label == white) {
        if (after_green && white_start < 0) white_start = v;
        continue;
      }
      if (label == green && white_start >= 0 && white_start - v <= options_.max_line_width_px) {
        if (out.line_points.size() == options_.max_line_points) return;
        const double v_mid = 0.5 * (white_start + v + 1) + 0.5;
        if (const auto ground = world::intersect_plane(intrinsics_, camera_, u + 0.5, v_mid))
          out.line_points.push_back({static_cast<float>(u + 0.5), static_cast<float>(v_mid), ground->head<2>()});
      }
      white_start = -1;
      after_green = label == green;
    }
  }
}

}  // namespace autocolor::vision
