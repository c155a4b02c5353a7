// The vision path on simulator frames (rendered, noisy, vignetted, clutter around the field), segmented with the
// baseline map trained on simulator ground truth (tests/support/sim_baseline_map.hpp): detection precision and
// recall per object kind, range and bearing errors against the true pose. Seeded: the same numbers every run.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/vision/object_ranging.hpp"
#include "core/vision/pipeline.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/frame_simulator.hpp"
#include "robot/sim/scene.hpp"
#include "tests/support/detection_scoring.hpp"
#include "tests/support/sim_baseline_map.hpp"

namespace autocolor::vision {
namespace {

struct KindStats : test::DetectionCounts {
  std::vector<double> range_error_ratio, bearing_error_deg;
};

double percentile(std::vector<double> values, double share) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(share * static_cast<double>(values.size() - 1))];
}

double mean(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return values.empty() ? 0 : sum / static_cast<double>(values.size());
}

// Per object: visible pixels of each colored band (truth labels inside the object's id).
std::vector<test::Visibility> visibility_of(const world::FieldStructure& field, const sim::SimulatedFrame& frame) {
  const int objects = static_cast<int>(field.objects.size());
  return test::visibility_of(field, frame.labels, [&frame, objects](int v, int u) {
    const int index = frame.object_ids(v, u) - sim::kFirstObjectId;
    return index >= 0 && index < objects ? index : -1;
  });
}

// An object the recognizer must find: every band shows enough pixels and nothing is cut off by the border.
bool detectable(const world::FieldObject& object, const test::Visibility& visibility) {
  return !visibility.clipped && test::shows_every_band(object, visibility);
}

std::map<world::ObjectKind, KindStats> run_frames(const scenario::Scenario& scenario, const color::ColorMap& map,
                                                  int count, std::uint64_t seed) {
  const world::FieldStructure& field = scenario.field;
  sim::FrameSimulator simulator(scenario);
  VisionPipeline pipeline(field, simulator.intrinsics());
  std::mt19937_64 rng(seed);
  // Standing on the field looking around, the head near the horizon where the landmarks are.
  std::uniform_real_distribution<double> x(-2500, 2500), y(-1600, 1600), heading(-std::numbers::pi, std::numbers::pi),
      pan(-1.2, 1.2), tilt(-0.35, 0.05);
  const scenario::Lighting lighting = scenario.lighting.at(0.0);
  std::map<world::ObjectKind, KindStats> stats;
  sim::SimulatedFrame frame;
  for (int i = 0; i < count; ++i) {
    const world::Pose2D pose{x(rng), y(rng), heading(rng)};
    const world::HeadAngles head{pan(rng), tilt(rng)};
    simulator.render(world::camera_pose(pose, head), lighting, rng, frame);
    const std::vector<test::Visibility> visible = visibility_of(field, frame);
    const FrameObjects& objects = pipeline.process(frame.image, map, head);
    test::score_detections(field, objects.detections, visible, stats, detectable,
                           [&pose](const Detection& detection, const world::FieldObject& object, KindStats& kind) {
      const world::RangeBearing truth = world::range_bearing(pose, object.position);
      kind.range_error_ratio.push_back(std::abs(detection.measurement.range - truth.range) / truth.range);
      kind.bearing_error_deg.push_back(
          world::rad_to_deg(std::abs(world::normalize_angle(detection.measurement.bearing - truth.bearing))));
    });
  }
  return stats;
}

TEST(VisionOnSimulatorFrames, FindsTheLandmarksWithAccurateRangeAndBearingThroughTheBaselineMap) {
  const scenario::Scenario scenario = scenario::load_scenario(std::string(AUTOCOLOR_SCENARIO_DIR) + "/default.json");
  const color::ColorMap map = test::train_baseline_map(scenario, 30, 1);
  const auto stats = run_frames(scenario, map, 600, 77);
  const char* names[] = {"beacon", "goal", "ball", "robot"};
  for (const auto& [kind, s] : stats)
    std::printf("%-6s detectable %4d found %4d detections %4d false %3d  precision %.3f recall %.3f  "
                "|range err| mean %.1f%% p90 %.1f%%  |bearing err| mean %.2f p90 %.2f deg\n",
                names[static_cast<int>(kind)], s.detectable, s.found, s.detections, s.false_detections, s.precision(),
                s.recall(), 100 * mean(s.range_error_ratio), 100 * percentile(s.range_error_ratio, 0.9),
                mean(s.bearing_error_deg), percentile(s.bearing_error_deg, 0.9));
  const KindStats& beacons = stats.at(world::ObjectKind::Beacon);
  const KindStats& goals = stats.at(world::ObjectKind::Goal);
  const KindStats& balls = stats.at(world::ObjectKind::Ball);
  ASSERT_GE(beacons.detectable, 200);
  ASSERT_GE(goals.detectable, 60);
  ASSERT_GE(balls.detectable, 40);
  // Measured (600 frames, seed 77): precision 1.000 for every kind; recall 0.962 / 1.000 / 0.937. Bounds: the
  // measured recall less three binomial standard deviations; precision ≥ 0.98 (no ghosts of 630 detections).
  EXPECT_GE(beacons.precision(), 0.98);
  EXPECT_GE(goals.precision(), 0.98);
  EXPECT_GE(balls.precision(), 0.98);
  EXPECT_GE(beacons.recall(), 0.93);
  EXPECT_GE(goals.recall(), 0.95);
  EXPECT_GE(balls.recall(), 0.85);
  // Range: a beacon's 200 mm of bands span ≈ 24 rows at 1.6 m, so one row of edge error is ≈ 4% (measured mean
  // 2.2%); a goal's visible face may lie up to half its footprint off its centre, and its edges slope when it is
  // seen off the image centre, so they are read in the centroid's column (measured 2.9%; 4.8% from the box's
  // extreme rows); the ball's range
  // comes from its ground contact (measured 1.0%). Bearing: one pixel is 0.30° (measured 0.07°, goals 0.49°:
  // a quarter of an 800 mm mouth seen aslant at 2 m is 5.7°).
  const double pixel_deg = world::rad_to_deg(std::atan(1.0 / world::CameraIntrinsics{}.fx()));
  EXPECT_LE(mean(beacons.range_error_ratio), 0.04);
  EXPECT_LE(percentile(beacons.range_error_ratio, 0.9), 0.08);
  EXPECT_LE(mean(goals.range_error_ratio), 0.04);
  EXPECT_LE(mean(balls.range_error_ratio), 0.03);
  EXPECT_LE(mean(beacons.bearing_error_deg), pixel_deg);
  EXPECT_LE(mean(balls.bearing_error_deg), pixel_deg);
  EXPECT_LE(mean(goals.bearing_error_deg), 1.5);
}

// Goals 0.7–2.5 m away, in front of the robot, the head panned so that many are cut by the image's side: the
// recognizer marks exactly those whose box touches the left or right border, and their bearing (the visible
// part's centroid) is far off the goal's centre, which is why localization does not use them
// (localization::landmark_observations).
TEST(VisionOnSimulatorFrames, MarksGoalsCutAtTheSideWhoseBearingIsTheVisiblePartsOnly) {
  const scenario::Scenario scenario = scenario::load_scenario(std::string(AUTOCOLOR_SCENARIO_DIR) + "/default.json");
  const color::ColorMap map = test::train_baseline_map(scenario, 30, 1);
  sim::FrameSimulator simulator(scenario);
  VisionPipeline pipeline(scenario.field, simulator.intrinsics());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> range(700, 2500), side(-1.0, 1.0), pan(-0.9, 0.9);
  std::vector<double> cut_error_deg, whole_error_deg;
  sim::SimulatedFrame frame;
  for (std::size_t index = 0; index < scenario.field.objects.size(); ++index) {
    const world::FieldObject& goal = scenario.field.objects[index];
    if (goal.kind != world::ObjectKind::Goal) continue;
    const double into_field = std::atan2(-goal.position.y(), -goal.position.x());
    for (int i = 0; i < 40; ++i) {
      const double r = range(rng), angle = into_field + side(rng);
      const Eigen::Vector2d at = goal.position + r * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      const world::Pose2D pose{at.x(), at.y(), std::atan2(goal.position.y() - at.y(), goal.position.x() - at.x())};
      const world::HeadAngles head{pan(rng), -0.1};
      simulator.render(world::camera_pose(pose, head), scenario.lighting.at(0.0), rng, frame);
      for (const Detection& detection : pipeline.process(frame.image, map, head).detections) {
        const bool touches_side = detection.box.x == 0 || detection.box.br().x == simulator.intrinsics().width;
        EXPECT_EQ(detection.cut_at_side, touches_side);
        if (detection.object_index != static_cast<int>(index)) continue;
        const double error = world::rad_to_deg(std::abs(
            world::normalize_angle(detection.measurement.bearing - world::range_bearing(pose, goal.position).bearing)));
        (detection.cut_at_side ? cut_error_deg : whole_error_deg).push_back(error);
      }
    }
  }
  std::printf("goals cut at the side %zu, |bearing err| mean %.2f max %.2f deg; whole %zu, mean %.2f deg\n",
              cut_error_deg.size(), mean(cut_error_deg), percentile(cut_error_deg, 1.0), whole_error_deg.size(),
              mean(whole_error_deg));
  // Measured (seed 3): 48 cut goals, bearing off by 8.3° on average (up to 26°), 17 whole ones 1.5°; the
  // filter's bearing noise is 4°.
  ASSERT_GE(cut_error_deg.size(), 20u);
  ASSERT_GE(whole_error_deg.size(), 10u);
  EXPECT_GT(mean(cut_error_deg), 6.0);
  EXPECT_LE(mean(whole_error_deg), 2.5);
}


// Heldout-7's two goals stand side by side in one corner, the yellow one nearer the field: from most of the
// field the yellow goal hides a side of the blue one. The recognizer marks the blue goal hidden at the side when
// the simulator's ground truth says so (its visible pixels end short of where they end with the yellow goal
// taken away), and never the yellow goal in front; a hidden goal's bearing (the visible part's centroid) is
// off its centre, which is why localization does not use it (a learning session's heading went 4° to 12° off in
// that corner while it did).
TEST(VisionOnSimulatorFrames, MarksAGoalANearerGoalHidesAtTheSideWhoseBearingIsTheVisiblePartsOnly) {
  const scenario::Scenario scenario = scenario::load_scenario(std::string(AUTOCOLOR_SCENARIO_DIR) + "/heldout-7.json");
  const auto index_of = [](const scenario::Scenario& scene, std::string_view id) {
    for (std::size_t i = 0; i < scene.field.objects.size(); ++i)
      if (scene.field.objects[i].id == id) return i;
    ADD_FAILURE() << id << " is not in the scenario";
    return std::size_t{0};
  };
  const std::size_t yellow_goal = index_of(scenario, "goal-yellow"), blue_goal = index_of(scenario, "goal-blue");
  scenario::Scenario blue_alone = scenario;
  blue_alone.field.objects.erase(blue_alone.field.objects.begin() + static_cast<std::ptrdiff_t>(yellow_goal));
  const auto blue_id = [&](const scenario::Scenario& scene) {
    return static_cast<std::uint8_t>(sim::kFirstObjectId + index_of(scene, "goal-blue"));
  };

  const color::ColorMap map = test::train_baseline_map(scenario, 30, 1);
  sim::FrameSimulator simulator(scenario), alone_simulator(blue_alone);
  VisionPipeline pipeline(scenario.field, simulator.intrinsics());
  const Eigen::Vector2d between =
      0.5 * (scenario.field.objects[yellow_goal].position + scenario.field.objects[blue_goal].position);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> range(900, 2600), direction(-1.6, -0.2), pan(-0.3, 0.3);
  std::vector<double> hidden_error_deg, whole_error_deg;
  int blue_agrees = 0, blue_seen = 0, yellow_marked = 0;
  sim::SimulatedFrame frame, alone;
  for (int i = 0; i < 120; ++i) {
    const double angle = direction(rng);
    const Eigen::Vector2d at = between + range(rng) * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    const world::Pose2D pose{at.x(), at.y(), std::atan2(between.y() - at.y(), between.x() - at.x())};
    const world::HeadAngles head{pan(rng), -0.1};
    const world::CameraPose camera = world::camera_pose(pose, head);
    simulator.render(camera, scenario.lighting.at(0.0), rng, frame);
    alone_simulator.render(camera, scenario.lighting.at(0.0), rng, alone);
    const cv::Rect visible = cv::boundingRect(frame.object_ids == blue_id(scenario));
    const cv::Rect whole = cv::boundingRect(alone.object_ids == blue_id(blue_alone));
    const bool truly_hidden = visible.x > whole.x + 1 || visible.br().x < whole.br().x - 1;
    for (const Detection& detection : pipeline.process(frame.image, map, head).detections) {
      const std::size_t index = static_cast<std::size_t>(detection.object_index);
      if ((index != yellow_goal && index != blue_goal) || detection.cut_at_side) continue;
      if (index == yellow_goal) {
        yellow_marked += detection.hidden_at_side;
      } else {
        ++blue_seen;
        blue_agrees += detection.hidden_at_side == truly_hidden;
      }
      const double error = world::rad_to_deg(std::abs(world::normalize_angle(
          detection.measurement.bearing - world::range_bearing(pose, scenario.field.objects[index].position).bearing)));
      (detection.hidden_at_side ? hidden_error_deg : whole_error_deg).push_back(error);
    }
  }
  std::printf("blue goal marked as the truth says in %d of %d views, yellow marked %d; hidden %zu, |bearing err| mean "
              "%.2f max %.2f deg; whole %zu, mean %.2f max %.2f deg\n",
              blue_agrees, blue_seen, yellow_marked, hidden_error_deg.size(), mean(hidden_error_deg),
              percentile(hidden_error_deg, 1.0), whole_error_deg.size(), mean(whole_error_deg),
              percentile(whole_error_deg, 1.0));
  // Measured (seed 5): 74 of 75 blue views as the truth says, the yellow goal never; hidden 57, bearing off by
  // 7.9° on average (up to 17.8°), whole 24, 1.6°.
  ASSERT_GE(hidden_error_deg.size(), 20u);
  ASSERT_GE(whole_error_deg.size(), 10u);
  EXPECT_GE(blue_agrees, 0.95 * blue_seen);
  EXPECT_EQ(yellow_marked, 0);
  EXPECT_GT(mean(hidden_error_deg), 5.0);
  EXPECT_LE(mean(whole_error_deg), 2.5);
}
}  // namespace
}  // namespace autocolor::vision
