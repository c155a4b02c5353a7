// Where the learner points the head: at the band expected to give the most samples, and never at one the
// extraction will reject as hidden. The case: challenge-6's goalkeeper lying 150 mm in front of the yellow goal.
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/learning/gaze.hpp"
#include "tests/support/label_scene.hpp"

namespace autocolor::learning {
namespace {

world::FieldStructure with_goalkeeper(world::FieldStructure field) {
  world::FieldObject goalkeeper{.id = "robot-goalie", .kind = world::ObjectKind::Robot, .position = {2550, 0},
                                .bands = {{FieldColor::DarkBlue, 0, 280}}, .width_mm = 180, .depth_mm = 300,
                                .height_mm = 280, .facing_rad = world::deg_to_rad(90)};
  field.objects.push_back(goalkeeper);
  return field;
}

// Everything but yellow known, so the yellow band on the pink beacon is learnable beside its pink band.
LearnedColors all_but_yellow() {
  std::mt19937_64 rng(3);
  LearnedColors colors;
  const std::vector<std::pair<FieldColor, cv::Vec3b>> levels = {{FieldColor::Green, {90, 110, 110}},
                                                                {FieldColor::White, {200, 128, 128}},
                                                                {FieldColor::Blue, {70, 170, 110}},
                                                                {FieldColor::Pink, {150, 120, 190}}};
  for (const auto& [color, level] : levels) {
    const std::vector<cv::Vec3b> samples = {level, level + cv::Vec3b(2, 1, 1), level - cv::Vec3b(2, 1, 1)};
    colors.learn(color, samples, rng);
  }
  return colors;
}

int index_of(const world::FieldStructure& field, const char* id) {
  return static_cast<int>(field.find(id) - field.objects.data());
}

// From (0, -1500) facing 30° right the goal is 59° to the left, 3.1 m off; the beacon 18° to the right, 1.4 m.
const world::Pose2D kOblique{0, -1500, world::deg_to_rad(-30)};

TEST(Gaze, LooksAtTheLargestBandWhenNothingHidesIt) {
  const world::FieldStructure field = autocolor::test::legged_league_field();
  const std::optional<Gaze> gaze = choose_gaze(field, world::CameraIntrinsics{}, {}, kOblique, {}, FieldColor::Yellow,
                                               all_but_yellow(), ExtractionOptions{});
  ASSERT_TRUE(gaze);
  EXPECT_EQ(gaze->object, index_of(field, "goal-yellow"));
  EXPECT_LT(gaze->occluded_share, 0.01);
}

TEST(Gaze, TurnsFromAGoalHiddenBeyondTheExtractionsLimitToAClearBand) {
  const world::FieldStructure field = with_goalkeeper(autocolor::test::legged_league_field());
  const ExtractionOptions extraction;
  const std::optional<Gaze> gaze = choose_gaze(field, world::CameraIntrinsics{}, {}, kOblique, {}, FieldColor::Yellow,
                                               all_but_yellow(), extraction);
  ASSERT_TRUE(gaze);
  EXPECT_EQ(gaze->object, index_of(field, "beacon-yellow-over-pink"));
  EXPECT_LE(gaze->occluded_share, extraction.max_occluded_share);
  EXPECT_GT(gaze->expected_samples, 0);

  // The goal, looked at anyway, is hidden beyond the limit: with the limit raised the head goes back to it.
  ExtractionOptions lenient = extraction;
  lenient.max_occluded_share = 0.9;
  const std::optional<Gaze> at_goal = choose_gaze(field, world::CameraIntrinsics{}, {}, kOblique, {},
                                                  FieldColor::Yellow, all_but_yellow(), lenient);
  ASSERT_TRUE(at_goal);
  EXPECT_EQ(at_goal->object, index_of(field, "goal-yellow"));
  EXPECT_GT(at_goal->occluded_share, extraction.max_occluded_share);
}

}  // namespace
}  // namespace autocolor::learning
