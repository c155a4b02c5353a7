// Learning sessions against the simulated ERS-7 in hard scenes: a color seen later in another light joins its model
// (appearance_review.hpp), a band hidden where the walk ended is looked at from nearby, white's scan, a sunlit band,
// a dim goal the map's white reaches, a long walk among robots.

#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/color/evaluation.hpp"
#include "core/agent/corrected_robot.hpp"
#include "core/learning/camera_calibration.hpp"
#include "core/learning/known_color_tracker.hpp"
#include "core/learning/learning_session.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/sim/simulated_robot.hpp"
#include "tests/learning/simulated_scenes.hpp"

namespace autocolor::learning {
namespace {

struct PlanRun {
  SessionResult session;
  double recall = 0;  // of the color over the ground-truth frames
  int blocked_steps = 0;  // the simulated body's steps an obstacle stopped
};

// `lens_corrected`: the vignetting correction is measured at the start first and applied, as in Table I's runs.
PlanRun run_plan(const scenario::Scenario& scene, int start, std::uint64_t seed, const std::vector<LearningStep>& plan,
                 const SessionOptions& options, FieldColor scored, bool lens_corrected = false) {
  sim::SimulatedRobotOptions robot_options;
  robot_options.start_pose_index = start;
  robot_options.seed = seed;
  sim::SimulatedRobot simulated(scene, robot_options);
  agent::VignettingCorrectedRobot corrected(simulated);
  if (lens_corrected) calibrate_camera(corrected, scene.field, scene.start_poses.at(start));
  agent::Robot& robot = lens_corrected ? static_cast<agent::Robot&>(corrected) : simulated;
  std::mt19937_64 rng(seed), filter_rng(seed + 7);
  KnownColorTracker tracker(robot, scene.field, filter_rng);
  PlanRun run{run_learning_session(robot, scene.field, scene.start_poses.at(start), plan, tracker, options, rng), 0,
              0};
  run.blocked_steps = simulated.blocked_steps();
  if (const color::ColorMap* map = run.session.colors.map()) {
    const std::vector<std::string> names(color::kFieldColorNames.begin(), color::kFieldColorNames.end());
    std::vector<color::LabelledFrame> frames = test::ground_truth_frames(scene, 20, 98);
    if (corrected.correction())  // seen as the map was learned, through the correction
      for (color::LabelledFrame& frame : frames) corrected.correction()->apply(frame.image, frame.image);
    run.recall = color::evaluate_segmentation(*map, frames, names)
                     .per_label[color::label_of(scored)]
                     .recall();
  }
  return run;
}

// The plan's last step learned `color`, and the map reaches Table I's 90% recall on it (the run's scored color).
void expect_last_step_learned(const PlanRun& run, FieldColor color) {
  const StepOutcome& last = run.session.steps.back();
  std::cout << color::name_of(color) << ": " << last.message << "; recall " << run.recall << "\n";
  ASSERT_EQ(last.color, color);
  EXPECT_TRUE(last.learned);
  EXPECT_GE(run.recall, 0.9);
}

// heldout-9's low sun from +x lights the beacons' sides turned to it twice as bright as the carpet and leaves the
// others at a third. Its start 6's global plan learns pink on the blue-pink beacon from its shaded side; the
// map then missed the lit pinks (recall 0.54 over Table I's frames). The last look around sees a lit pink band.
TEST(SecondLooks, PinkSeenInTheSunAfterItsShadedSideWasLearnedJoinsItsModel) {
  const scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/heldout-9.json");
  const std::vector<LearningStep> plan = {{{-1200, 1500, world::deg_to_rad(-120)}, FieldColor::Blue},
                                          {{0, 900, world::deg_to_rad(-30)}, FieldColor::Yellow},
                                          {{1200, 1500, world::deg_to_rad(30)}, FieldColor::Pink}};
  SessionOptions without;
  without.review.enabled = false;
  const PlanRun once = run_plan(scene, 6, 17, plan, without, FieldColor::Pink);
  const PlanRun reviewed = run_plan(scene, 6, 17, plan, SessionOptions{}, FieldColor::Pink);
  for (const ColorExtension& extension : reviewed.session.extensions)
    std::cout << color::name_of(extension.color) << ": " << extension.message << "\n";
  std::cout << "pink recall " << once.recall << " from one side, " << reviewed.recall << " reviewed\n";
  EXPECT_TRUE(once.session.extensions.empty());
  EXPECT_LT(once.recall, 0.9);
  ASSERT_FALSE(reviewed.session.extensions.empty());
  EXPECT_GE(reviewed.recall, 0.9);
}

// heldout-10's eight robots: start 3's global plan looks for pink from (1800, -1500, -120 deg), where the walk left
// the robot with the pink band 43% behind a defender (the learner takes at most 35%). From nearby it is in view.
// Walked in one leg a walk, as when this was found: in legs of a metre this seed's walk ends where the band shows.
// Seed 3 (55% hidden): with seed 14, the one before the walking filter weighed line points for the gait's shake,
// the walk now ends where the band shows.
TEST(SecondLooks, ABandHiddenBehindARobotWhereTheWalkEndedIsLookedAtFromNearby) {
  const scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/heldout-10.json");
  const std::vector<LearningStep> plan = {{{2400, -900, world::deg_to_rad(60)}, FieldColor::Yellow},
                                          {{1200, -900, world::deg_to_rad(180)}, FieldColor::Blue},
                                          {{1800, -1500, world::deg_to_rad(-120)}, FieldColor::Pink}};
  SessionOptions repositioning;
  repositioning.max_leg_mm = 1e6;
  SessionOptions staying = repositioning;
  staying.max_repositions = 0;
  const PlanRun stayed = run_plan(scene, 3, 3, plan, staying, FieldColor::Pink);
  const PlanRun moved = run_plan(scene, 3, 3, plan, repositioning, FieldColor::Pink);
  std::cout << "pink from where the walk ended: " << stayed.session.steps.back().message << "\nfrom nearby: "
            << moved.session.steps.back().message << "; recall " << moved.recall << "\n";
  EXPECT_FALSE(stayed.session.steps.back().learned);
  EXPECT_EQ(stayed.session.steps.back().rejection, Rejection::Occluded);
  ASSERT_TRUE(moved.session.steps.back().learned);
  EXPECT_GE(moved.recall, 0.9);
}

// The same plan with Table I's seed for heldout-10's start 3: the walk ends with pink hidden again, and the pose
// near the target that predicts the most samples stood 0.35 m from the band, which filled the view beside the
// defender; the map learned there called no ground-truth pink pink. Enough samples, nearest the target, is a view
// at an ordinary range, anchored by the yellow band above. (Since the walking filter weighs line points for the
// gait's shake the close view learns pink too, recall 1.00 from 0.36 m; no seed of 1001-1022 reproduced the bad
// map, two of them a close view rejected. What is tested is that the ordinary view is the one taken.)
TEST(SecondLooks, TheLookFromNearbyTakesEnoughSamplesNotTheMost) {
  const scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/heldout-10.json");
  const std::vector<LearningStep> plan = {{{2400, -900, world::deg_to_rad(60)}, FieldColor::Yellow},
                                          {{1800, -1500, world::deg_to_rad(-120)}, FieldColor::Pink},
                                          {{1200, -900, world::deg_to_rad(180)}, FieldColor::Blue}};
  SessionOptions most;
  most.reposition_enough_samples = 1e9;
  const PlanRun closest = run_plan(scene, 3, 1014, plan, most, FieldColor::Pink);
  const PlanRun enough = run_plan(scene, 3, 1014, plan, SessionOptions{}, FieldColor::Pink);
  const Eigen::Vector2d band = scene.field.objects.at(1).position;  // beacon-yellow-pink
  const StepOutcome& near = closest.session.steps.at(3);
  const StepOutcome& ordinary = enough.session.steps.at(3);
  std::cout << "the most: " << near.message << " from " << (near.believed_pose.position() - band).norm()
            << " mm, recall " << closest.recall << "\nenough: " << ordinary.message << " from "
            << (ordinary.believed_pose.position() - band).norm() << " mm, recall " << enough.recall << "\n";
  ASSERT_EQ(near.color, FieldColor::Pink);
  EXPECT_LT((near.believed_pose.position() - band).norm(), 500);
  ASSERT_TRUE(ordinary.learned);
  EXPECT_TRUE(ordinary.anchored);
  EXPECT_GT((ordinary.believed_pose.position() - band).norm(), 500);
  EXPECT_GE(enough.recall, 0.9);
}

// heldout-14's floodlights light the lines fully (they clip to a bluish white) and the beacons' white poles by the
// fill alone, a quarter of the light. From start 1 the scan sees no line near enough and 1725 samples of poles:
// trusted as white (at 717cb43) they gave a white that missed the lines, recall 0.25 (Table I's seed, global plan).
// What counts is the white of the lines: the scan turns to see them.
TEST(WhiteScan, AScanThatSawOnlyThePolesTurnsForTheLines) {
  const scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/heldout-14.json");
  const std::vector<LearningStep> plan = {{{1200, 900, world::deg_to_rad(-30)}, FieldColor::Yellow},
                                          {{600, 1500, world::deg_to_rad(30)}, FieldColor::Pink},
                                          {{0, 900, world::deg_to_rad(180)}, FieldColor::Blue}};
  const PlanRun run = run_plan(scene, 1, 1012, plan, SessionOptions{}, FieldColor::White);
  const StepOutcome& white = run.session.steps.at(1);
  std::cout << "white: " << white.message << ", " << white.samples << " samples; recall " << run.recall << "\n";
  ASSERT_EQ(white.color, FieldColor::White);
  ASSERT_TRUE(white.learned);
  EXPECT_NE(white.message.find("lines"), std::string::npos);
  EXPECT_GE(run.recall, 0.9);
}

// challenge-5's start 1 sees too little line and turns; one view of the turned scan registered its line region onto
// the yellow goal behind the goal line: 102 yellow samples, one surface alone. Pooled into white's histogram they
// made white claim every yellow pixel (white precision 0.30), and the planned look at the yellow goal was rejected
// as "misplaced", 607 of its 697 pixels white (Table I's seed and global plan). Tested as one surface seen from
// several views, the pool drops that view.
TEST(WhiteScan, AViewOfTheGoalBehindTheLineIsDroppedFromWhitesPool) {
  const scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/challenge-5.json");
  const std::vector<LearningStep> plan = {{{2400, 900, world::deg_to_rad(-120)}, FieldColor::Blue},
                                          {{1800, 1500, world::deg_to_rad(150)}, FieldColor::Pink},
                                          {{-600, 900, world::deg_to_rad(0)}, FieldColor::Yellow}};
  const PlanRun run = run_plan(scene, 1, 4012, plan, SessionOptions{}, FieldColor::Yellow);
  const StepOutcome& white = run.session.steps.at(1);
  std::cout << "white: " << white.message << "\n";
  ASSERT_EQ(white.color, FieldColor::White);
  EXPECT_NE(white.message.find("unlike the others dropped"), std::string::npos);
  expect_last_step_learned(run, FieldColor::Yellow);
}

// heldout-9's low sun from +x: start 3's global plan looks at the pink band of the blue-pink beacon from 1.2 m,
// with the sun on one side of the band and the fill on the other. By the MAD 38% of the band was outliers and pink
// was never learned (Table I's seed and plan); its two sides are one pigment lit by two mixes of the lights, as a
// goal's faces are.
TEST(SunlitBeacon, ABandLitOnOneSideAndShadedOnTheOtherIsOneSurface) {
  const scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/heldout-9.json");
  const std::vector<LearningStep> plan = {{{1200, 300, world::deg_to_rad(180)}, FieldColor::Blue},
                                          {{2400, -900, world::deg_to_rad(60)}, FieldColor::Yellow},
                                          {{2400, 300, world::deg_to_rad(120)}, FieldColor::Pink}};
  expect_last_step_learned(run_plan(scene, 3, 14, plan, SessionOptions{}, FieldColor::Pink), FieldColor::Pink);
}

// heldout-13's dim hall (180 lux, 3000 K): start 1 learns white from 30 line pixels, and the map's white, blurred for
// other views, reaches the dim yellow goal 28 levels away in Cb. The planned look at the goal found all 493 of its
// pixels white and was rejected as "misplaced" (Table I's seed and global plan, the lens corrected as there). Those
// pixels are unlike white's samples: the goal is taken as yellow.
TEST(DimGoal, AGoalTheMapsWhiteReachesButWhitesSamplesDoNotIsLearned) {
  const scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/heldout-13.json");
  const std::vector<LearningStep> plan = {{{600, 1500, world::deg_to_rad(-150)}, FieldColor::Blue},
                                          {{0, 1500, world::deg_to_rad(180)}, FieldColor::Pink},
                                          {{-600, 900, world::deg_to_rad(-30)}, FieldColor::Yellow}};
  const PlanRun run = run_plan(scene, 1, 12, plan, SessionOptions{}, FieldColor::Yellow, true);
  expect_last_step_learned(run, FieldColor::Yellow);
  EXPECT_NE(run.session.steps.back().message.find("the map calls white are unlike its samples"), std::string::npos);
}

// heldout-14's overhead floodlights: start 10 sees no line near enough in its scan or its turn, and white was
// learned from the beacons' poles in the fill alone (recall 0.25). The lines seen while looking around after the
// walks are found by the carpet and pooled, though lit 2.1 times as brightly (Table I's seed and global plan).
TEST(WhiteScan, LinesSeenLookingAroundJoinAWhiteLearnedFromThePolesAlone) {
  const scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/heldout-14.json");
  const std::vector<LearningStep> plan = {{{-600, -300, world::deg_to_rad(180)}, FieldColor::Blue},
                                          {{0, -900, world::deg_to_rad(30)}, FieldColor::Yellow},
                                          {{-2400, -1500, world::deg_to_rad(-30)}, FieldColor::Pink}};
  const PlanRun run = run_plan(scene, 10, 1021, plan, SessionOptions{}, FieldColor::White, true);
  std::cout << "white: " << run.session.steps.at(1).message << "; recall " << run.recall << "\n";
  ASSERT_EQ(run.session.steps.at(1).color, FieldColor::White);
  EXPECT_TRUE(run.session.steps.at(1).learned);
  EXPECT_GE(run.recall, 0.9);
}

// heldout-10's eight robots: start 8's global plan walks 5 m from the blue goal to the far pink beacon. Walked as
// one open-loop leg, the gait's drift took the body into the robot beside that beacon, which the legs went on
// measuring as steps: the belief ended 1.2 m ahead of the body and pink's look was misplaced (Table I's seed and
// plan; since the yellow goal's keeper is no longer learned as yellow, the one-leg body walks into the robot for
// longer and its session takes a pink of recall 0 from a later look). Legs of at most a metre, each re-routed
// from the belief the filter corrected on the way, pass it. Since the walking filter weighs line points for the
// gait's shake, the one leg pushes for 110 steps and the filter still corrects the belief (pink recall 1.00, 0
// before); the legs of a metre do not push at all.
TEST(ShortLegs, AWalkAcrossAFieldOfRobotsIsWalkedInLegsTheFilterCorrects) {
  const scenario::Scenario scene = scenario::load_scenario(AUTOCOLOR_SCENARIO_DIR "/heldout-10.json");
  const std::vector<LearningStep> plan = {{{-1200, 900, world::deg_to_rad(0)}, FieldColor::Yellow},
                                          {{-2400, 300, world::deg_to_rad(-120)}, FieldColor::Blue},
                                          {{2400, 1500, world::deg_to_rad(150)}, FieldColor::Pink}};
  SessionOptions one_leg;
  one_leg.max_leg_mm = 1e6;
  const PlanRun long_legs = run_plan(scene, 8, 1019, plan, one_leg, FieldColor::Pink, true);
  const PlanRun short_legs = run_plan(scene, 8, 1019, plan, SessionOptions{}, FieldColor::Pink, true);
  std::cout << "one leg: " << long_legs.session.steps.back().message << "; " << long_legs.blocked_steps
            << " blocked steps; pink recall " << long_legs.recall << "; legs of a metre: " << short_legs.blocked_steps
            << " blocked steps\n";
  EXPECT_GT(long_legs.blocked_steps, 100);
  EXPECT_EQ(short_legs.blocked_steps, 0);
  expect_last_step_learned(short_legs, FieldColor::Pink);
}

}  // namespace
}  // namespace autocolor::learning
