// Learning against the simulated ERS-7 on the default scenario: the projection against the simulator's
// per-pixel ground truth, and a whole session learning the five localization colors.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <utility>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/color/evaluation.hpp"
#include "core/learning/camera_calibration.hpp"
#include "core/learning/known_color_tracker.hpp"
#include "core/learning/learning_session.hpp"
#include "core/learning/structure_view.hpp"
#include "tests/learning/simulated_scenes.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/frame_simulator.hpp"
#include "robot/sim/sensor.hpp"
#include "robot/sim/simulated_robot.hpp"

namespace autocolor::learning {
namespace {

using test::default_scenario;
using test::ground_truth_frames;
using test::looking_poses;

// A session of the start scans alone (green, white, the turn for white when the scan finds too little) by a
// robot at its start pose, which it knows exactly.
SessionResult start_scans(const scenario::Scenario& scene, const sim::SimulatedRobotOptions& robot_options,
                          const SessionOptions& options) {
  sim::SimulatedRobot robot(scene, robot_options);
  std::mt19937_64 rng(3), filter_rng(4);
  KnownColorTracker tracker(robot, scene.field, filter_rng);
  return run_learning_session(robot, scene.field, scene.start_poses.at(robot_options.start_pose_index), {}, tracker,
                              options, rng);
}

TEST(SimulatedLearning, ProjectionMatchesTheSimulatorsGroundTruth) {
  // Both cast pixel-centre rays through the same camera model against the same solids; they differ only at
  // silhouette edges (single precision in the simulator) and where a line meets the carpet's edge.
  const scenario::Scenario& scene = default_scenario();
  sim::FrameSimulator simulator(scene);
  std::mt19937_64 rng(3);
  sim::SimulatedFrame frame;
  const world::CameraIntrinsics intrinsics;
  for (FieldColor color : {FieldColor::Green, FieldColor::White, FieldColor::Pink, FieldColor::Yellow, FieldColor::Blue}) {
    double intersection = 0, union_pixels = 0;
    for (const world::CameraPose& camera : looking_poses(scene.field, 20, 17)) {
      simulator.render(camera, scene.lighting.at(0), rng, frame);
      const StructureView view = render_structure(scene.field, intrinsics, camera);
      cv::Mat1b predicted, truth, both, either;
      cv::compare(view.labels, color::label_of(color), predicted, cv::CMP_EQ);
      cv::compare(frame.labels, color::label_of(color), truth, cv::CMP_EQ);
      cv::bitwise_and(predicted, truth, both);
      cv::bitwise_or(predicted, truth, either);
      intersection += cv::countNonZero(both);
      union_pixels += cv::countNonZero(either);
    }
    ASSERT_GT(union_pixels, 0);
    EXPECT_GE(intersection / union_pixels, 0.98) << color::name_of(color);
  }
}

// A plan of short moves: yellow from the yellow goal, pink from the beacon whose other band is yellow (anchored
// by it), blue from the beacon whose other band is pink (anchored by it), each from 1.1 m in front of the object
// towards the field's centre.
std::vector<LearningStep> facing_plan(const world::FieldStructure& field) {
  auto in_front = [](const world::FieldObject& object, FieldColor color) {
    const Eigen::Vector2d towards_centre = -object.position.normalized();
    const Eigen::Vector2d at = object.position + 1100 * towards_centre;
    return LearningStep{{at.x(), at.y(), std::atan2(-towards_centre.y(), -towards_centre.x())}, color};
  };
  std::vector<LearningStep> plan;
  plan.push_back(in_front(*field.find("goal-yellow"), FieldColor::Yellow));
  plan.push_back(in_front(*field.find("beacon-pink-yellow"), FieldColor::Pink));
  plan.push_back(in_front(*field.find("beacon-pink-blue"), FieldColor::Blue));
  return plan;
}

TEST(SimulatedLearning, ASessionOnTheDefaultFieldLearnsTheFiveColorsWith90PercentRecall) {
  const scenario::Scenario& scene = default_scenario();
  sim::SimulatedRobot robot(scene);
  std::mt19937_64 rng(21);
  DeadReckoning tracker(robot);  // the particle filter is not used: with yellow alone known it drifts off
  const SessionOptions options;
  std::vector<StepOutcome> reported;
  const std::vector<LearningStep> plan = facing_plan(scene.field);
  const SessionResult result = run_learning_session(robot, scene.field, scene.start_poses.at(0), plan, tracker,
                                                    options, rng, [&](const StepOutcome& step) { reported.push_back(step); });
  ASSERT_EQ(reported.size(), 5u);
  for (const StepOutcome& step : result.steps)
    EXPECT_TRUE(step.learned) << color::name_of(step.color) << ": " << step.message;
  ASSERT_NE(result.colors.map(), nullptr);
  EXPECT_GE(result.illumination_histograms.size(), 3u);  // enough for an illumination model
  EXPECT_LT(result.robot_seconds, 180);                  // DESIGN §6: at most 3 minutes of robot time
  std::cout << "robot seconds " << result.robot_seconds << ", frames " << result.frames << ", histograms "
            << result.illumination_histograms.size() << "\n";
  for (const StepOutcome& step : result.steps)
    std::cout << color::name_of(step.color) << ": " << step.message << " [" << step.model << ", "
              << step.frames_accepted << "/" << step.frames_looked << " frames, sd " << step.uncertainty.position_mm
              << " mm " << world::rad_to_deg(step.uncertainty.heading_rad) << " deg]\n";

  // 20 ground-truth frames from poses the session never stood at.
  sim::FrameSimulator simulator(scene);
  std::vector<color::LabelledFrame> frames;
  sim::SimulatedFrame frame;
  for (const world::CameraPose& camera : looking_poses(scene.field, 20, 99)) {
    simulator.render(camera, scene.lighting.at(0), rng, frame);
    frames.push_back({frame.image.clone(), frame.labels.clone()});
  }
  const std::vector<std::string> names(color::kFieldColorNames.begin(), color::kFieldColorNames.end());
  const color::SegmentationScore score = color::evaluate_segmentation(*result.colors.map(), frames, names);
  for (FieldColor color : {FieldColor::Green, FieldColor::White, FieldColor::Pink, FieldColor::Yellow, FieldColor::Blue}) {
    const color::LabelScore& label = score.per_label[color::label_of(color)];
    std::cout << color::name_of(color) << " recall " << label.recall() << " precision " << label.precision() << "\n";
    EXPECT_GE(label.recall(), 0.90) << color::name_of(color);
  }
}

// Legs whose odometry calls a walk done when it covered 70% of the way (the slip the gait draws per walk, made
// systematic), and a tracker that knows the true pose: what the lines and landmarks give the session.
class ShortWalkingRobot : public agent::Robot {
 public:
  explicit ShortWalkingRobot(sim::SimulatedRobot& legs) : legs_(legs) {}
  agent::RobotDescription describe() const override { return legs_.describe(); }
  double now() const override { return legs_.now(); }
  std::optional<agent::CameraFrame> next_frame() override { return legs_.next_frame(); }
  world::Pose2D take_odometry() override { return legs_.take_odometry(); }
  void walk(const agent::WalkCommand& command) override {
    const world::Pose2D& target = command.relative_target;
    legs_.walk(agent::WalkCommand::relative({kCovered * target.x, kCovered * target.y, target.theta}));
  }
  void stop_walking() override { legs_.stop_walking(); }
  bool is_walking() const override { return legs_.is_walking(); }
  void set_head(const world::HeadAngles& head) override { legs_.set_head(head); }
  static constexpr double kCovered = 0.7;

 private:
  sim::SimulatedRobot& legs_;
};

class TruePoseTracker : public PoseTracker {
 public:
  TruePoseTracker(agent::Robot& robot, const sim::SimulatedRobot& truth) : robot_(robot), truth_(truth) {}
  void start_at(const world::Pose2D&) override {}
  std::optional<agent::CameraFrame> next_frame(const color::ColorMap*) override { return robot_.next_frame(); }
  world::Pose2D pose() const override { return truth_.true_pose(); }
  PoseUncertainty uncertainty() const override { return {40, world::deg_to_rad(2)}; }

 private:
  agent::Robot& robot_;
  const sim::SimulatedRobot& truth_;
};

TEST(SimulatedLearning, AWalkThatFellShortIsWalkedAgainFromTheCorrectedBelief) {
  const scenario::Scenario& scene = default_scenario();
  const world::Pose2D start = scene.start_poses.at(0);
  const auto way_to = [&](const LearningStep& step) { return std::hypot(step.target.x - start.x, step.target.y - start.y); };
  const std::vector<LearningStep> plan = facing_plan(scene.field);
  const LearningStep step = *std::max_element(plan.begin(), plan.end(), [&](const auto& a, const auto& b) {
    return way_to(a) < way_to(b);
  });
  const double way = way_to(step);
  ASSERT_GT(way, 1500);
  auto distance_left = [&](int corrective_walks) {
    sim::SimulatedRobot legs(scene);
    ShortWalkingRobot robot(legs);
    TruePoseTracker tracker(robot, legs);
    SessionOptions options;
    options.max_corrective_walks = corrective_walks;
    options.max_leg_mm = 1e6;  // one leg a walk: only the corrective walks start again from the belief
    std::mt19937_64 rng(5);
    const SessionResult result = run_learning_session(robot, scene.field, start, {&step, 1}, tracker, options, rng);
    const world::Pose2D looked_from = result.steps.back().believed_pose;
    return std::hypot(looked_from.x - step.target.x, looked_from.y - step.target.y);
  };
  // Without a second walk the robot stops about 30% of the way short; each walk again covers 70% of what is
  // left, so one more brings it within 9% of the way, under the tolerance.
  const double open_loop = distance_left(0);
  EXPECT_NEAR(open_loop, (1 - ShortWalkingRobot::kCovered) * way, 0.1 * way);
  EXPECT_LE(distance_left(SessionOptions{}.max_corrective_walks), SessionOptions{}.arrival_tolerance_mm);
}

// Line pixels the start scan's head poses are predicted to see at `body` after the extraction's margin.
int scanned_line_pixels(const world::FieldStructure& field, const world::Pose2D& body, const SessionOptions& options) {
  const int margin = options.extraction.margin_px;
  int pixels = 0;
  for (double tilt : options.scan_tilts_rad)
    for (double pan : options.scan_pans_rad) {
      cv::Mat1b lines = render_structure(field, world::CameraIntrinsics{},
                                         world::camera_pose(body, {pan, tilt}, {}, options.head_geometry))
                            .mask_of(Surface::line());
      cv::erode(lines, lines, cv::getStructuringElement(cv::MORPH_RECT, {2 * margin + 1, 2 * margin + 1}));
      pixels += cv::countNonZero(lines);
    }
  return pixels;
}

TEST(SimulatedLearning, AStartThatSeesNoLineTurnsInPlaceAndLearnsWhite) {
  // challenge-5's start 5 faces the empty -x half: every line the head can reach is too thin after the margin.
  const scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/challenge-5.json");
  sim::SimulatedRobotOptions robot_options;
  robot_options.start_pose_index = 5;
  const world::Pose2D start = scene.start_poses.at(robot_options.start_pose_index);
  ASSERT_EQ(scanned_line_pixels(scene.field, start, SessionOptions{}), 0);
  auto white_scan = [&](int line_scan_headings) {
    SessionOptions options;
    options.line_scan_headings = line_scan_headings;
    const SessionResult result = start_scans(scene, robot_options, options);
    return std::pair{result.steps.at(1), result};
  };
  EXPECT_FALSE(white_scan(0).first.learned);
  const auto [white, session] = white_scan(SessionOptions{}.line_scan_headings);
  ASSERT_TRUE(white.learned) << white.message << " sd " << white.uncertainty.position_mm << " mm " << world::rad_to_deg(white.uncertainty.heading_rad) << " deg";
  // It turned in place: the heading changed by a multiple of 45° (give or take the gait), the position did not.
  const double turned = world::normalize_angle(white.believed_pose.theta - start.theta);
  EXPECT_GT(std::abs(turned), world::deg_to_rad(30));
  EXPECT_NEAR(std::remainder(turned, std::numbers::pi / 4), 0, world::deg_to_rad(10));
  EXPECT_LT(std::hypot(white.believed_pose.x - start.x, white.believed_pose.y - start.y), 100);
  EXPECT_GT(scanned_line_pixels(scene.field, white.believed_pose, SessionOptions{}), 30);

  const std::vector<color::LabelledFrame> frames = ground_truth_frames(scene, 20, 98);
  const std::vector<std::string> names(color::kFieldColorNames.begin(), color::kFieldColorNames.end());
  const color::SegmentationScore score = color::evaluate_segmentation(*session.colors.map(), frames, names);
  const color::LabelScore& white_score = score.per_label[color::label_of(FieldColor::White)];
  std::cout << white.message << "; recall " << white_score.recall() << ", precision " << white_score.precision() << "\n";
  EXPECT_GE(white_score.recall(), 0.9);
  EXPECT_GE(white_score.precision(), 0.9);
}

// A daemon relearns a light wherever it stands, and it only believes where: here 67 mm and 3° off under 2800 K.
// Taken as exact, the start scan's white regions lie beside the poles and lines, on the wall and floor behind,
// and white then claims the yellow goal too. With the filter's spread the scan registers its view and finds the
// lines by the carpet around them.
TEST(SimulatedLearning, ATurnInPlaceKeepsThePositionsCertaintyForTheLineScan) {
  // heldout-6's start 4 faces the wall of goals 0.4 m away: it turns 187° for the lines, which moves the body
  // 4 mm and leaves the heading 8.6° off. The tracker, seeing only the carpet, spreads the position to 72 mm
  // meanwhile; with that spread every line is too thin for its margin or lies beyond the margin's limit.
  const scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/heldout-6.json");
  sim::SimulatedRobotOptions robot_options;
  robot_options.start_pose_index = 4;
  robot_options.seed = 1014;
  const world::Pose2D start = scene.start_poses.at(robot_options.start_pose_index);
  auto white_scan = [&](double turned_position_sd_mm) {
    SessionOptions options;
    options.turned_position_sd_mm = turned_position_sd_mm;
    return start_scans(scene, robot_options, options);
  };
  EXPECT_FALSE(white_scan(72).steps.at(1).learned);
  const SessionResult session = white_scan(SessionOptions{}.turned_position_sd_mm);
  const StepOutcome& white = session.steps.at(1);
  ASSERT_TRUE(white.learned) << white.message;
  EXPECT_GT(std::abs(world::normalize_angle(white.believed_pose.theta - start.theta)), world::deg_to_rad(90));

  const std::vector<color::LabelledFrame> frames = ground_truth_frames(scene, 20, 98);
  const std::vector<std::string> names(color::kFieldColorNames.begin(), color::kFieldColorNames.end());
  const color::LabelScore white_score =
      color::evaluate_segmentation(*session.colors.map(), frames, names).per_label[color::label_of(FieldColor::White)];
  std::cout << white.samples << " white samples; recall " << white_score.recall() << ", precision "
            << white_score.precision() << "\n";
  EXPECT_GE(white_score.recall(), 0.9);
  EXPECT_GE(white_score.precision(), 0.9);
}

TEST(SimulatedLearning, WalksAroundTheWallOfGoalsAndLearnsBeyondIt) {
  // heldout-6: both goals back to back across the field's middle. The walk from the blue goal's look to the
  // yellow goal's, on the far side, went straight through both (the simulator let it): the tracker, seeing
  // the goals' insides, was 274 mm and 14° off at the yellow look, and 1.2 m off at the pink one after it.
  // Routed around the wall, the body never touches an object and every color is learned.
  const scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/heldout-6.json");
  sim::SimulatedRobotOptions robot_options;
  robot_options.start_pose_index = 5;
  robot_options.seed = 1016;
  sim::SimulatedRobot robot(scene, robot_options);
  std::mt19937_64 rng(1016), filter_rng(1023);
  KnownColorTracker tracker(robot, scene.field, filter_rng);
  const std::vector<LearningStep> plan = {{{-1200, -300, world::deg_to_rad(30)}, FieldColor::Blue},
                                          {{2400, 1500, world::deg_to_rad(-150)}, FieldColor::Yellow},
                                          {{-2400, 900, world::deg_to_rad(-90)}, FieldColor::Pink}};
  std::vector<double> look_errors_mm;
  const SessionResult session = run_learning_session(
      robot, scene.field, scene.start_poses.at(robot_options.start_pose_index), plan, tracker, SessionOptions{}, rng,
      [&](const StepOutcome& step) {
        if (!step.scanned)
          look_errors_mm.push_back((step.believed_pose.position() - robot.true_pose().position()).norm());
      });
  EXPECT_EQ(robot.blocked_steps(), 0);
  for (const StepOutcome& step : session.steps) EXPECT_TRUE(step.learned) << color::name_of(step.color) << ": " << step.message;
  ASSERT_EQ(look_errors_mm.size(), 3u);
  std::cout << "pose error at the looks: " << look_errors_mm[0] << ", " << look_errors_mm[1] << ", " << look_errors_mm[2] << " mm\n";
  EXPECT_LT(look_errors_mm[1], 274);
  EXPECT_LT(look_errors_mm[2], 500);
}

TEST(SimulatedLearning, AStartKnownOnlyByBeliefScansWhiteWithItsSpread) {
  scenario::Scenario scene = default_scenario();
  scene.lighting = scenario::LightingSchedule::constant({1000, 2800});
  sim::SimulatedRobotOptions robot_options;
  robot_options.start_pose_index = 3;
  robot_options.seed = 14;
  const world::Pose2D believed =
      world::compose(scene.start_poses.at(robot_options.start_pose_index), {-60, 30, world::deg_to_rad(-3)});

  const std::vector<color::LabelledFrame> frames = ground_truth_frames(scene, 20, 98);
  struct WhiteScore {
    double precision;     // over the field colors' pixels (color::evaluate_segmentation)
    double yellow_taken;  // the share of yellow's pixels labelled white
  };
  const std::vector<std::string> names(color::kFieldColorNames.begin(), color::kFieldColorNames.end());
  auto scan_from = [&](const SessionStart& start) {
    sim::SimulatedRobot robot(scene, robot_options);
    std::mt19937_64 rng(3), filter_rng(4);
    KnownColorTracker tracker(robot, scene.field, filter_rng);
    // The scan stays where it is: with the turn for the lines (white's scan counts the lines' samples, and from
    // here it saw only the pole) the misplaced pole no longer decides white, and the failure would not show.
    SessionOptions options;
    options.line_scan_headings = 0;
    const SessionResult result = run_learning_session(robot, scene.field, start, {}, tracker, options, rng);
    EXPECT_TRUE(result.steps.at(1).learned) << result.steps.at(1).message;
    const color::ColorMap* map = result.colors.map();
    if (!map) return WhiteScore{0, 1};
    double yellow = 0, yellow_as_white = 0;
    for (const color::LabelledFrame& truth : frames) {
      const color::LabelImage labels = map->apply(truth.image);
      for (int v = 0; v < labels.rows; ++v)
        for (int u = 0; u < labels.cols; ++u) {
          if (truth.labels(v, u) != color::label_of(FieldColor::Yellow)) continue;
          ++yellow;
          yellow_as_white += labels(v, u) == color::label_of(FieldColor::White);
        }
    }
    const color::SegmentationScore score = color::evaluate_segmentation(*map, frames, names);
    return WhiteScore{score.per_label[color::label_of(FieldColor::White)].precision(), yellow_as_white / yellow};
  };
  const WhiteScore as_exact = scan_from(SessionStart(believed));
  const WhiteScore with_spread = scan_from(SessionStart(believed, KnownColorTrackerOptions{}.min_uncertainty));
  std::cout << "taken as exact: white precision " << as_exact.precision << ", yellow labelled white "
            << as_exact.yellow_taken << "; with its spread: " << with_spread.precision << ", "
            << with_spread.yellow_taken << "\n";
  EXPECT_LT(as_exact.precision, 0.8);  // the failure this guards against
  EXPECT_GT(as_exact.yellow_taken, 0.3);
  EXPECT_GE(with_spread.precision, 0.95);
  EXPECT_LE(with_spread.yellow_taken, 0.02);
}

// The simulated camera's lens darkens red, green and blue to 0.30, 0.42 and 0.72 at the corners. From its start
// pose the robot sees enough near carpet to measure green and blue, the carpet's strong channels, within 0.03.
// The carpet's red is clipped at 0 by the camera's boost: red is measured on the lines where the head sees enough
// of them from the start, else it takes green's gain. In the dim hall (heldout-13) the carpet's blue clips too,
// and the lines measure it.
TEST(SimulatedLearning, TheStartPosesCarpetAndLinesGiveTheCamerasFalloff) {
  const Eigen::Array3d truth = sim::SensorOptions{}.corner_gain.array();
  struct Case {
    const char* file;
    std::size_t start;
    std::array<int, 3> measured_on;  // 0 the carpet, 1 the lines, -1 green's gain taken
  };
  for (const Case& c : {Case{"/default.json", 0, {1, 0, 0}}, Case{"/default.json", 7, {-1, 0, 0}},
                        Case{"/challenge-2.json", 3, {1, 0, 0}}, Case{"/heldout-13.json", 3, {1, 0, 1}},
                        Case{"/heldout-13.json", 8, {1, 0, 1}}, Case{"/heldout-13.json", 9, {-1, 0, -1}}}) {
    const scenario::Scenario scene = scenario::load_scenario(std::string(AUTOCOLOR_SCENARIO_DIR) + c.file);
    sim::SimulatedRobotOptions robot_options;
    robot_options.start_pose_index = c.start;
    sim::SimulatedRobot legs(scene, robot_options);
    agent::VignettingCorrectedRobot robot(legs);
    const CameraCalibrationOptions options;
    const CameraCalibration calibration =
        calibrate_camera(robot, scene.field, scene.start_poses.at(c.start), options);
    const std::string where = std::string(c.file) + " start " + std::to_string(c.start);
    std::cout << where << ": " << calibration.estimate.message << " (" << calibration.frames << " frames, "
              << calibration.line_views << " line views, " << calibration.robot_seconds << " s)\n";
    ASSERT_TRUE(calibration.estimate.ok) << where << ": " << calibration.estimate.message;
    ASSERT_TRUE(robot.correction().has_value());
    EXPECT_EQ(calibration.estimate.measured_on, c.measured_on) << where;
    const Eigen::Array3d& gain = calibration.estimate.vignetting.corner_gain;
    for (int channel = 0; channel < 3; ++channel) {
      if (c.measured_on[static_cast<std::size_t>(channel)] < 0)
        EXPECT_EQ(gain[channel], gain[1]) << where << " channel " << channel;
      else
        EXPECT_NEAR(gain[channel], truth[channel], 0.03) << where << " channel " << channel;
    }
    EXPECT_LT(calibration.robot_seconds, 8.0) << where;
  }
}

}  // namespace
}  // namespace autocolor::learning
