#include "core/vision/objects.hpp"

#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/vision/object_ranging.hpp"
#include "tests/support/detection_scoring.hpp"
#include "tests/support/label_scene.hpp"

namespace autocolor::vision {
namespace {

using color::FieldColor;

const world::CameraIntrinsics kErs7;

// Per object: its visible pixels per colored band in a rendered scene.
std::vector<test::Visibility> visibility_of(const world::FieldStructure& field, const test::LabelScene& scene) {
  return test::visibility_of(field, scene.labels, [&scene](int v, int u) { return int{scene.object_index(v, u)}; });
}

// Segmentation noise: a share of pixels gets a random label or none.
void add_label_noise(color::LabelImage& labels, double share, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  std::uniform_int_distribution<int> label(0, 5);
  for (auto& pixel : labels)
    if (unit(rng) < share) pixel = static_cast<std::uint8_t>(unit(rng) < 0.5 ? color::kUnknownLabel : label(rng));
}

struct KindStats : test::DetectionCounts {
  double max_range_error_over_tolerance = 0, max_bearing_error_over_tolerance = 0;
  double sum_abs_range_error_ratio = 0, sum_abs_bearing_error_deg = 0;
  int measured = 0;
};

// Range tolerance: two rows of error in the object's image height (each edge ±½ row, a shared band boundary,
// the cylinder's silhouette) at the true range, plus 2% for the visible surface standing in for the centre.
// A goal's visible face may be any part of its footprint (a side seen aslant and close), so it gets half the
// footprint's diagonal instead.
double range_tolerance(const world::FieldObject& object, double true_range) {
  switch (object.kind) {
    case world::ObjectKind::Beacon:
      return 2 * range_error_per_pixel(kErs7, true_range, object.bands.back().top_mm - object.bands.front().bottom_mm) +
             0.02 * true_range;
    case world::ObjectKind::Goal:
      return 2 * range_error_per_pixel(kErs7, true_range, object.height_mm) +
             0.5 * std::hypot(object.width_mm, object.depth_mm);
    default:
      return 2 * range_error_per_pixel(kErs7, true_range, 260 - object.radius_mm) + 0.02 * true_range;
  }
}

// Bearing tolerance: the centroid column within 1.5 pixels; for a goal seen aslant the visible centroid may also
// lie up to a quarter of its mouth off its footprint centre.
double bearing_tolerance(const world::FieldObject& object, double true_range) {
  const double pixels = 1.5 / kErs7.fx();
  return object.kind == world::ObjectKind::Goal ? pixels + std::atan2(0.25 * object.width_mm, true_range) : pixels;
}

std::map<world::ObjectKind, KindStats> run_scenes(int scene_count, double noise_share, std::uint64_t seed) {
  const world::FieldStructure field = test::legged_league_field();
  ObjectRecognizer recognizer(field, kErs7);
  RegionExtractor extractor(kErs7.width, kErs7.height);
  FrameObjects objects = recognizer.make_output();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(-2500, 2500), y(-1700, 1700), heading(-std::numbers::pi, std::numbers::pi),
      pan(-1.2, 1.2), tilt(-0.4, 0.1);
  std::map<world::ObjectKind, KindStats> stats;
  for (int s = 0; s < scene_count; ++s) {
    const world::Pose2D pose{x(rng), y(rng), heading(rng)};
    const world::HeadAngles head{pan(rng), tilt(rng)};
    test::LabelScene scene = test::render_label_scene(field, kErs7, world::camera_pose(pose, head));
    const std::vector<test::Visibility> visible = visibility_of(field, scene);
    add_label_noise(scene.labels, noise_share, rng);
    extractor.extract(scene.labels);
    recognizer.recognize(extractor, scene.labels, head, objects);
    for (const Detection& detection : objects.detections)
      EXPECT_EQ(detection.kind, field.objects[static_cast<std::size_t>(detection.object_index)].kind);
    test::score_detections(field, objects.detections, visible, stats, test::shows_every_band,
                           [&pose](const Detection& detection, const world::FieldObject& object, KindStats& kind) {
      const world::RangeBearing truth = world::range_bearing(pose, object.position);
      const double range_error = std::abs(detection.measurement.range - truth.range);
      const double bearing_error = std::abs(world::normalize_angle(detection.measurement.bearing - truth.bearing));
      kind.max_range_error_over_tolerance =
          std::max(kind.max_range_error_over_tolerance, range_error / range_tolerance(object, truth.range));
      kind.max_bearing_error_over_tolerance =
          std::max(kind.max_bearing_error_over_tolerance, bearing_error / bearing_tolerance(object, truth.range));
      kind.sum_abs_range_error_ratio += range_error / truth.range;
      kind.sum_abs_bearing_error_deg += world::rad_to_deg(bearing_error);
      ++kind.measured;
    });
  }
  return stats;
}

void report(const std::map<world::ObjectKind, KindStats>& stats) {
  const char* names[] = {"beacon", "goal", "ball", "robot"};
  for (const auto& [kind, s] : stats)
    std::printf("%-7s detectable %4d found %4d detections %4d false %3d  precision %.3f recall %.3f  "
                "mean |range err| %.1f%%  mean |bearing err| %.2f deg  worst range/tol %.2f bearing/tol %.2f\n",
                names[static_cast<int>(kind)], s.detectable, s.found, s.detections, s.false_detections, s.precision(),
                s.recall(), s.measured ? 100 * s.sum_abs_range_error_ratio / s.measured : 0.0,
                s.measured ? s.sum_abs_bearing_error_deg / s.measured : 0.0, s.max_range_error_over_tolerance,
                s.max_bearing_error_over_tolerance);
}

TEST(ObjectRecognizer, FindsEveryKindWithRangeAndBearingWithinPixelTolerancesOnCleanScenes) {
  const auto stats = run_scenes(300, 0.0, 41);
  report(stats);
  for (const auto& [kind, s] : stats) {
    EXPECT_GE(s.detectable, 20) << "too few scenes show this kind to measure it";
    EXPECT_EQ(s.false_detections, 0);
    EXPECT_GE(s.recall(), 0.95);
    EXPECT_LE(s.max_range_error_over_tolerance, 1.0);
    EXPECT_LE(s.max_bearing_error_over_tolerance, 1.0);
  }
}

TEST(ObjectRecognizer, KeepsPrecisionUnderSegmentationNoise) {
  const auto stats = run_scenes(300, 0.03, 42);
  report(stats);
  for (const auto& [kind, s] : stats) {
    EXPECT_GE(s.precision(), 0.98);
    EXPECT_GE(s.recall(), 0.85);
  }
}

}  // namespace
}  // namespace autocolor::vision

namespace autocolor::vision {
namespace {

// A frame of the pink-over-yellow beacon from the field's centre, as a base for the cases below.
struct BeaconView {
  world::FieldStructure field = test::legged_league_field();
  world::Pose2D pose{0, 0, std::atan2(1950.0, 1350.0)};
  world::HeadAngles head{0, -0.1};
  test::LabelScene scene = test::render_label_scene(field, kErs7, world::camera_pose(pose, head));
};

std::vector<Detection> recognize(const world::FieldStructure& field, const color::LabelImage& labels,
                                 const world::HeadAngles& head) {
  ObjectRecognizer recognizer(field, kErs7);
  RegionExtractor extractor(kErs7.width, kErs7.height);
  FrameObjects objects = recognizer.make_output();
  extractor.extract(labels);
  recognizer.recognize(extractor, labels, head, objects);
  return objects.detections;
}

TEST(ObjectRecognizer, WhichColorIsOnTopNamesTheBeacon) {
  const BeaconView view;
  auto detections = recognize(view.field, view.scene.labels, view.head);
  ASSERT_EQ(detections.size(), 1u);
  EXPECT_EQ(view.field.objects[static_cast<std::size_t>(detections[0].object_index)].id, "beacon-pink-over-yellow");
  EXPECT_EQ(detections[0].bands[0].color, FieldColor::Yellow);
  EXPECT_EQ(detections[0].bands[1].color, FieldColor::Pink);
  // Flip the image upside down: now yellow is on top, which is the other beacon (its range is nonsense, so it
  // must fail the geometric check rather than be reported as the pink-over-yellow one).
  color::LabelImage flipped;
  cv::flip(view.scene.labels, flipped, 0);
  for (const Detection& d : recognize(view.field, flipped, view.head))
    EXPECT_NE(view.field.objects[static_cast<std::size_t>(d.object_index)].id, "beacon-pink-over-yellow");
  // A structure without a yellow-over-pink beacon or with the bands swapped names it accordingly.
  world::FieldStructure swapped = view.field;
  std::swap(swapped.objects[0].bands[0].color, swapped.objects[0].bands[1].color);
  std::swap(swapped.objects[1].bands[0].color, swapped.objects[1].bands[1].color);
  detections = recognize(swapped, view.scene.labels, view.head);
  ASSERT_EQ(detections.size(), 1u);
  EXPECT_EQ(swapped.objects[static_cast<std::size_t>(detections[0].object_index)].id, "beacon-yellow-over-pink");
}

TEST(ObjectRecognizer, EqFourRatioCountsTheExpectedColorInTheBox) {
  BeaconView view;
  auto detections = recognize(view.field, view.scene.labels, view.head);
  ASSERT_EQ(detections.size(), 1u);
  const ColorCoverage clean = detections[0].bands[1];
  EXPECT_GT(clean.ratio(), 0.85);
  // Relabel every other pixel of the pink band's box as unknown (a map that no longer knows half of pink).
  color::LabelImage degraded = view.scene.labels.clone();
  for (int v = clean.box.y; v < clean.box.y + clean.box.height; ++v)
    for (int u = clean.box.x + (v % 2); u < clean.box.x + clean.box.width; u += 2)
      if (degraded(v, u) == color::label_of(FieldColor::Pink)) degraded(v, u) = color::kUnknownLabel;
  const int kept = cv::countNonZero(degraded(clean.box) == color::label_of(FieldColor::Pink));
  for (const Detection& d : recognize(view.field, degraded, view.head)) {
    if (d.kind != world::ObjectKind::Beacon) continue;
    EXPECT_EQ(d.bands[1].color_pixels, cv::countNonZero(degraded(d.bands[1].box) == color::label_of(FieldColor::Pink)));
    EXPECT_EQ(d.bands[1].counted_pixels, d.bands[1].box.area());
    EXPECT_LT(d.bands[1].ratio(), 0.6 * clean.ratio());
  }
  EXPECT_GT(kept, 0);
}

// A goal seen aslant shows two faces whose outline fills its box by the view's angle, not by the map: eq. 4
// counts its color among the pixels of its color or of none in its region's rows (brute force below).
TEST(ObjectRecognizer, AGoalsEqFourRatioIsTakenOverItsRowsNotItsBox) {
  const world::FieldStructure field = test::legged_league_field();
  const int yellow_goal = 4;
  ASSERT_EQ(field.objects[yellow_goal].id, "goal-yellow");
  const world::Pose2D pose{1300, 1100, std::atan2(-1100.0, 1550.0)};  // 55° off the goal's axis, 1.9 m away
  const world::HeadAngles head{0, -0.2};
  test::LabelScene scene = test::render_label_scene(field, kErs7, world::camera_pose(pose, head));
  const auto yellow = color::label_of(FieldColor::Yellow);
  const cv::Rect box = cv::boundingRect(scene.object_index == yellow_goal);
  ASSERT_GT(box.area(), 400);
  const auto goal_of = [&](const color::LabelImage& labels) {
    for (const Detection& d : recognize(field, labels, head))
      if (d.object_index == yellow_goal) return std::optional<ColorCoverage>(d.bands[0]);
    return std::optional<ColorCoverage>();
  };
  const std::optional<ColorCoverage> clean = goal_of(scene.labels);
  ASSERT_TRUE(clean);
  EXPECT_EQ(clean->ratio(), 1.0);
  const double box_share = static_cast<double>(cv::countNonZero(scene.labels(box) == yellow)) / box.area();
  EXPECT_LT(box_share, 0.9) << "the faces aslant leave the box's corners to the carpet and the wall";

  // A patch of the goal the map lost: it is counted, and nothing outside the goal's rows is.
  color::LabelImage degraded = scene.labels.clone();
  const cv::Rect lost(box.x + box.width / 3, box.y + box.height / 3, box.width / 4, box.height / 3);
  degraded(lost).setTo(color::kUnknownLabel);
  int yellow_pixels = 0, unlabelled = 0;
  for (int v = box.y; v < box.br().y; ++v) {
    int first = -1, last = -1;
    for (int u = box.x; u < box.br().x; ++u)
      if (degraded(v, u) == yellow) { if (first < 0) first = u; last = u; }
    for (int u = first; first >= 0 && u <= last; ++u) {
      yellow_pixels += degraded(v, u) == yellow;
      unlabelled += degraded(v, u) == color::kUnknownLabel;
    }
  }
  const std::optional<ColorCoverage> patched = goal_of(degraded);
  ASSERT_TRUE(patched);
  EXPECT_EQ(patched->color_pixels, yellow_pixels);
  EXPECT_EQ(patched->counted_pixels, yellow_pixels + unlabelled);
  EXPECT_EQ(unlabelled, lost.area());
  EXPECT_LT(patched->ratio(), 1.0 - 0.5 * lost.area() / static_cast<double>(yellow_pixels + lost.area()));
}

TEST(ObjectRecognizer, ClutterOffTheFieldAndSpeckleOnItDoNotBecomeObjects) {
  const world::FieldStructure field = test::legged_league_field();
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> x(-2500, 2500), y(-1700, 1700), heading(-std::numbers::pi, std::numbers::pi);
  std::uniform_int_distribution<int> column(0, 200), row(0, 150), size(2, 30), color(2, 5);
  int false_detections = 0, scenes = 0;
  for (int s = 0; s < 150; ++s) {
    const world::Pose2D pose{x(rng), y(rng), heading(rng)};
    const world::HeadAngles head{0, 0};
    test::LabelScene scene = test::render_label_scene(field, kErs7, world::camera_pose(pose, head));
    const std::vector<test::Visibility> visible = visibility_of(field, scene);
    // Posters on the walls: blobs of object colors on the background above the horizon. (A goal-shaped blob
    // standing on the floor at the carpet's edge looks like a goal in one frame; the filter's gate handles that.)
    const world::CameraPose camera = world::camera_pose(pose, head);
    for (int b = 0; b < 6; ++b) {
      const cv::Rect box(column(rng), row(rng), size(rng), size(rng));
      const cv::Rect clipped_box = box & cv::Rect(0, 0, kErs7.width, kErs7.height);
      const auto label = static_cast<std::uint8_t>(color(rng));
      for (int v = clipped_box.y; v < clipped_box.y + clipped_box.height; ++v)
        for (int u = clipped_box.x; u < clipped_box.x + clipped_box.width; ++u)
          if (scene.labels(v, u) == color::kUnknownLabel && world::pixel_ray(kErs7, camera, u + 0.5, v + 0.5).z() > 0)
            scene.labels(v, u) = label;
    }
    add_label_noise(scene.labels, 0.03, rng);
    ++scenes;
    for (const Detection& d : recognize(field, scene.labels, head)) {
      const auto& v = visible[static_cast<std::size_t>(d.object_index)];
      if (v.band_pixels[0] + v.band_pixels[1] == 0) ++false_detections;
    }
  }
  std::printf("clutter: %d false detections in %d scenes with 6 clutter blobs each\n", false_detections, scenes);
  EXPECT_LE(false_detections, scenes / 50);  // at most one frame in fifty sees a ghost
}

// Close in front of a goal with the head down, its top is out of view: it is still the goal, ranged from its
// bottom edge. A taller block in the goal's color standing on the floor (a table off the field that tungsten
// light turns goal-yellow) looks the same in the image except that, at the range its bottom edge gives, it
// reaches far above a goal's top: it is not a goal.
TEST(ObjectRecognizer, AGoalCutAtTheTopIsFoundAndATallerBlockIsNot) {
  const world::FieldStructure field = test::legged_league_field();
  const int yellow_goal = 4;
  ASSERT_EQ(field.objects[yellow_goal].id, "goal-yellow");
  int cut_at_top = 0, found = 0;
  for (double range = 1000; range <= 2400; range += 100) {
    for (double tilt : {-0.42, -0.5, -0.58}) {
      const world::Pose2D pose{2700 - range, 0, 0};
      const world::HeadAngles head{0, tilt};
      const test::LabelScene scene = test::render_label_scene(field, kErs7, world::camera_pose(pose, head));
      const cv::Rect box = cv::boundingRect(scene.object_index == yellow_goal);
      const bool top_cut_only = box.y == 0 && box.br().y < kErs7.height && box.x > 0 && box.br().x < kErs7.width;
      if (!top_cut_only) continue;
      ++cut_at_top;
      for (const Detection& d : recognize(field, scene.labels, head)) found += d.object_index == yellow_goal;
    }
  }
  std::printf("goals cut at the top: %d found of %d\n", found, cut_at_top);
  EXPECT_GE(cut_at_top, 20);
  EXPECT_EQ(found, cut_at_top);

  // The block: 130 columns wide from the image's top down to carpet 1.5 m ahead, as the table was seen.
  const world::HeadAngles level{0, 0};
  const world::CameraPose camera = world::camera_pose({}, level);
  const double range = 1500;
  auto ahead = [&](double height) {  // the point `range` ahead of the camera at `height` above the carpet
    return *world::project(kErs7, camera, camera.position + Eigen::Vector3d(range, 0, height - camera.position.z()));
  };
  const Eigen::Vector2d contact = ahead(0), goal_top = ahead(300);
  ASSERT_GT(goal_top.y(), 20) << "a goal's top at this range lies well inside the image";
  color::LabelImage labels(kErs7.height, kErs7.width, color::kUnknownLabel);
  const int contact_row = static_cast<int>(std::lround(contact.y()));
  labels.rowRange(contact_row, kErs7.height).setTo(color::label_of(FieldColor::Green));
  labels(cv::Rect(39, 0, 130, contact_row)).setTo(color::label_of(FieldColor::Yellow));
  EXPECT_TRUE(recognize(field, labels, level).empty());
}

// A goal stands on its goal line: below its region the line's few rows, then green. A goal-shaped block off the
// field (a box that tungsten light turns goal-yellow) stands on the floor beyond the carpet's edge, which a map
// may call white (gray under that light): not a goal, however goal-like its shape at that range.
TEST(ObjectRecognizer, AGoalStandsOnItsLineNotOnAFloorTheMapCallsWhite) {
  const world::FieldStructure field = test::legged_league_field();
  const world::HeadAngles level{0, 0};
  const world::CameraPose camera = world::camera_pose({}, level);
  const double range = 1500;
  auto row_at = [&](double distance, double height) {
    const Eigen::Vector3d point = camera.position + Eigen::Vector3d(distance, 0, height - camera.position.z());
    return static_cast<int>(std::lround(world::project(kErs7, camera, point)->y()));
  };
  const int top = row_at(range, 300), contact = row_at(range, 0);
  const int width = static_cast<int>(std::lround(kErs7.fx() * 800 / range));
  auto scene = [&](double white_mm) {
    color::LabelImage labels(kErs7.height, kErs7.width, color::kUnknownLabel);
    const int green_from = row_at(range - white_mm, 0);
    labels.rowRange(contact, green_from).setTo(color::label_of(FieldColor::White));
    labels.rowRange(green_from, kErs7.height).setTo(color::label_of(FieldColor::Green));
    labels(cv::Rect((kErs7.width - width) / 2, top, width, contact - top)).setTo(color::label_of(FieldColor::Yellow));
    return labels;
  };
  const auto on_line = recognize(field, scene(field.line_width_mm), level);
  ASSERT_EQ(on_line.size(), 1u);
  EXPECT_EQ(field.objects[static_cast<std::size_t>(on_line[0].object_index)].id, "goal-yellow");
  // From the body centre: the camera's reach ahead of it, the range, half the goal's depth.
  EXPECT_NEAR(on_line[0].measurement.range, camera.position.x() + range + 150, 0.05 * range);
  const int floor_rows = row_at(range - 600, 0) - contact;
  ASSERT_GE(floor_rows, 8) << "600 mm of floor spans rows enough to tell from a line";
  EXPECT_TRUE(recognize(field, scene(600), level).empty());
}

// Eq. 4 for the carpet counts, in each row of its largest green region (from its leftmost to its rightmost
// green pixel), green against unlabelled pixels: a line across it is neither, the wall above it is outside.
TEST(ObjectRecognizer, TheCarpetsShareIsGreenAmongGreenAndUnlabelledInItsRows) {
  color::LabelImage labels(kErs7.height, kErs7.width, color::kUnknownLabel);  // the wall
  const auto green = color::label_of(FieldColor::Green), white = color::label_of(FieldColor::White);
  for (int v = 60; v < kErs7.height; ++v)  // the carpet widens towards the bottom, as in perspective
    labels.row(v).colRange(std::max(0, 100 - (v - 60)), std::min(kErs7.width, 110 + (v - 60))).setTo(green);
  labels.rowRange(100, 104).setTo(white);                 // a line across the whole image
  labels(cv::Rect(100, 120, 10, 5)).setTo(color::kUnknownLabel);  // a patch the map lost
  const world::FieldStructure field = test::legged_league_field();
  ObjectRecognizer recognizer(field, kErs7);
  RegionExtractor extractor(kErs7.width, kErs7.height);
  FrameObjects objects = recognizer.make_output();
  extractor.extract(labels);
  recognizer.recognize(extractor, labels, {0, -0.5}, objects);
  // Brute force over the rows of the largest green region (below the line: the line splits the carpet, and
  // the lower part is the larger).
  int green_pixels = 0, unlabelled = 0, rows = 0;
  for (int v = 104; v < kErs7.height; ++v) {
    int first = -1, last = -1;
    for (int u = 0; u < kErs7.width; ++u)
      if (labels(v, u) == green) { if (first < 0) first = u; last = u; }
    if (first < 0) continue;
    ++rows;
    for (int u = first; u <= last; ++u) {
      green_pixels += labels(v, u) == green;
      unlabelled += labels(v, u) == color::kUnknownLabel;
    }
  }
  const CarpetObservation& carpet = objects.carpet;
  EXPECT_EQ(static_cast<int>(carpet.rows.size()), rows);
  EXPECT_EQ(carpet.counted.labelled, green_pixels);
  EXPECT_EQ(carpet.counted.unlabelled, unlabelled);
  EXPECT_EQ(unlabelled, 50);  // the lost patch, and nothing of the wall
  EXPECT_NEAR(carpet.ratio(), static_cast<double>(green_pixels) / (green_pixels + 50), 1e-12);
}

TEST(ObjectRecognizer, LinePointsLieOnThePaintedLines) {
  const world::FieldStructure field = test::legged_league_field();
  ObjectRecognizer recognizer(field, kErs7);
  RegionExtractor extractor(kErs7.width, kErs7.height);
  FrameObjects objects = recognizer.make_output();
  std::mt19937_64 rng(44);
  std::uniform_real_distribution<double> x(-2500, 2500), y(-1700, 1700), heading(-std::numbers::pi, std::numbers::pi);
  int points = 0, on_line = 0;
  for (int s = 0; s < 60; ++s) {
    const world::Pose2D pose{x(rng), y(rng), heading(rng)};
    const world::HeadAngles head{0, -0.5};
    const auto scene = test::render_label_scene(field, kErs7, world::camera_pose(pose, head));
    extractor.extract(scene.labels);
    recognizer.recognize(extractor, scene.labels, head, objects);
    for (const LinePoint& point : objects.line_points) {
      const world::Pose2D in_field = world::compose(pose, {point.ground_mm.x(), point.ground_mm.y(), 0});
      // Within a line width plus the ground footprint of one pixel at that distance of the painted centre.
      world::FieldStructure wider = field;
      wider.line_width_mm = field.line_width_mm + 2 * point.ground_mm.squaredNorm() / (kErs7.fy() * 260);
      ++points;
      on_line += wider.on_line(in_field.position());
    }
    EXPECT_GT(objects.carpet.pixels, 0);
  }
  std::printf("line points: %d of %d on a line\n", on_line, points);
  EXPECT_GT(points, 200);
  EXPECT_GE(on_line, 0.97 * points);
}

}  // namespace
}  // namespace autocolor::vision
