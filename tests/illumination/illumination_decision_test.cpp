#include "core/illumination/illumination_decision.hpp"

#include <gtest/gtest.h>

#include <random>

#include "tests/illumination/synthetic.hpp"

namespace autocolor::illumination {
namespace {

RangeTest within(double d_avg) { return {d_avg, 0.3, true}; }
RangeTest outside(double d_avg) { return {d_avg, 0.1, false}; }

TEST(IlluminationDecision, TrackedIlluminationWinsWhenWithinRange) {
  // Line 20 comes first: Ê in range keeps Ê even though the current one is in range too.
  const auto d = decide_illumination({within(0.2), within(0.1)}, 0, within(0.05));
  EXPECT_EQ(d.action, IlluminationAction::kStayWithTracked);
  EXPECT_EQ(d.illumination, 0u);
  ASSERT_TRUE(d.tracked.has_value());
  EXPECT_EQ(d.tracked->average_distance, 0.05);
  ASSERT_EQ(d.known.size(), 2u);
  EXPECT_EQ(d.known[1].average_distance, 0.1);
}

TEST(IlluminationDecision, StaysWithCurrentWhenWithinItsRange) {
  EXPECT_EQ(decide_illumination({outside(0.4), within(0.2)}, 1, outside(0.5)).action, IlluminationAction::kStay);
  const auto no_tracked = decide_illumination({outside(0.4), within(0.2)}, 1, std::nullopt);
  EXPECT_EQ(no_tracked.action, IlluminationAction::kStay);
  EXPECT_EQ(no_tracked.illumination, 1u);
  EXPECT_FALSE(no_tracked.tracked.has_value());
}

TEST(IlluminationDecision, SwitchesToTheClosestOtherIlluminationWithinRange) {
  const auto d = decide_illumination({outside(0.4), within(0.25), outside(0.3), within(0.15)}, 0, outside(0.5));
  EXPECT_EQ(d.action, IlluminationAction::kSwitch);
  EXPECT_EQ(d.illumination, 3u);
}

TEST(IlluminationDecision, NewIlluminationWhenNoneIsWithinRange) {
  const auto d = decide_illumination({outside(0.4), outside(0.3)}, 1, outside(0.5));
  EXPECT_EQ(d.action, IlluminationAction::kNewIllumination);
  EXPECT_EQ(d.illumination, 2u);  // the index the new illumination will get
  EXPECT_EQ(decide_illumination({}, 0, std::nullopt).action, IlluminationAction::kNewIllumination);
  EXPECT_STREQ(illumination_action_name(d.action), "new_illumination");
}

// End to end: two learned illuminations, test frames from each and from a third one.
TEST(IlluminationDecision, RecognisesWhichLearnedLightAFrameCameFrom) {
  std::mt19937_64 rng(9);
  const testing::SyntheticIllumination warm = testing::field_illumination();
  const testing::SyntheticIllumination cool = warm.shifted(-3, 1), dim = warm.shifted(3, -2);
  auto model_of = [&](const testing::SyntheticIllumination& light) {
    std::vector<RgPdf> set;
    for (int i = 0; i < 39; ++i) set.push_back(light.sample(rng, 1500).pdf());
    return IlluminationModel(std::move(set));
  };
  const std::vector<IlluminationModel> known = {model_of(warm), model_of(cool)};
  // A frame with so many pixels that its dAvg sits near the centre of its own light's averages.
  auto frame_of = [&](const testing::SyntheticIllumination& light) { return light.sample(rng, 1500).pdf(); };
  int stays = 0, switches = 0, news = 0;
  constexpr int kFrames = 40;
  for (int i = 0; i < kFrames; ++i) {
    stays += decide_illumination(known, 0, nullptr, frame_of(warm)).action == IlluminationAction::kStay;
    const auto to_cool = decide_illumination(known, 0, nullptr, frame_of(cool));
    switches += to_cool.action == IlluminationAction::kSwitch && to_cool.illumination == 1;
    news += decide_illumination(known, 0, nullptr, frame_of(dim)).action == IlluminationAction::kNewIllumination;
  }
  // Same light: within range with probability 0.95 each, so ≥ 34 of 40 unless something is wrong
  // (P(< 34) = 0.34% for a binomial(40, 0.95)); other lights are far out of each other's range.
  EXPECT_GE(stays, 34);
  EXPECT_GE(switches, 34);
  EXPECT_EQ(news, kFrames);
  // With a tracked Ê that the frame fits, Ê is kept even though the current illumination does not fit.
  RgPdf cool_frame = frame_of(cool);
  while (!known[1].test(cool_frame).within_range) cool_frame = frame_of(cool);
  const auto tracked = decide_illumination(known, 0, &known[1], cool_frame);
  EXPECT_EQ(tracked.action, IlluminationAction::kStayWithTracked);
  EXPECT_EQ(tracked.illumination, 0u);
  ASSERT_EQ(tracked.known.size(), 2u);
  EXPECT_FALSE(tracked.known[0].within_range);
  EXPECT_EQ(tracked.tracked->average_distance, tracked.known[1].average_distance);
}

}  // namespace
}  // namespace autocolor::illumination
