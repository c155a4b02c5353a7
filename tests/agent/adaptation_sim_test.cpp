// The adaptation experiments, small and seeded, on the simulated robot (full runs: docs/results-adaptation.md).
#include <cstdint>
#include <filesystem>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "robot/scenario/scenario.hpp"
#include "server/cli/experiments/table2_experiment.hpp"
#include "server/cli/experiments/table3_experiment.hpp"

namespace autocolor::experiments {
namespace {

const scenario::Scenario& default_scenario() {
  static const scenario::Scenario scenario =
      scenario::load_scenario(std::filesystem::path(AUTOCOLOR_SCENARIO_DIR) / "default.json");
  return scenario;
}

// Table II with one illuminant, two objects, one trial: the slow dimming is not a major change; without
// Adapt_minor the segmentation decays and the objects are lost half-way, with it it holds, the objects stay in
// view and the range error stays at the ranging's own (≈ 8 mm at 1.5 m). The recognizer rejects the shrunken
// blobs instead of ranging them wrongly, so the error of the frames that saw the object does not separate
// the rows (docs/results-adaptation.md).
TEST(Table2, AdaptMinorKeepsTheMeasurementsUnderASlowChange) {
  Table2Options options;
  options.trials = 1;
  options.seed = 5;
  options.illuminants = {default_slow_changes()[1]};
  options.objects = {"beacon-pink-yellow", "goal-blue"};
  const Table2Result result = run_table2_experiment(default_scenario(), options);
  ASSERT_EQ(result.rows.size(), 2u);
  const Table2Row& none = result.rows[0];
  const Table2Row& minor = result.rows[1];
  EXPECT_EQ(none.mode, agent::AdaptMode::Major);
  EXPECT_EQ(none.major_detections, 0);  // Detect_major does not catch it
  EXPECT_EQ(minor.major_detections, 0);
  EXPECT_GT(minor.minor_updates, 0);
  EXPECT_EQ(minor.undetected_trials, 0);
  EXPECT_LE(minor.dist_err_mm.mean, 25);  // the target
  // Seen in 99.9% against 62% of the interval's frames (seed 5; 57% before the goal may stand on a few
  // unlabelled rows above the carpet, as the decaying map leaves under it).
  EXPECT_GT(minor.detected_share.mean, none.detected_share.mean + 0.25);
  EXPECT_LT(none.detected_share.mean, 0.7);
  EXPECT_GT(minor.segmentation.mean, none.segmentation.mean + 0.15);
  EXPECT_GT(minor.segmentation.mean, 0.8);
}

// One trial of Table III's find-and-walk under one of its illuminants, row by row in the order of `conditions`.
Table3Result one_table3_trial(std::uint64_t seed, std::size_t illuminant, std::vector<Table3Condition> conditions,
                              double time_limit_s) {
  Table3Options options;
  options.trials = 1;
  options.seed = seed;
  options.illuminants = {default_table3_illuminants().at(illuminant)};
  options.conditions = std::move(conditions);
  options.time_limit_s = time_limit_s;
  Table3Result result = run_table3_experiment(default_scenario(), options);
  EXPECT_EQ(result.rows.size(), options.conditions.size());
  return result;
}

// Table III's sudden change with one illuminant and one trial: with Adapt_major the robot switches to the
// light's learned map and reaches the ball; with Adapt_minor alone it does not, or takes far longer.
TEST(Table3, ASuddenChangeNeedsAdaptMajor) {
  const Table3Result result = one_table3_trial(3, 0,
                                               {{LightChange::Constant, agent::AdaptMode::None},
                                                {LightChange::Sudden, agent::AdaptMode::Minor},
                                                {LightChange::Sudden, agent::AdaptMode::Both}},
                                               40);
  ASSERT_EQ(result.rows.size(), 3u);
  const Table3Row& constant = result.rows[0];
  const Table3Row& minor = result.rows[1];
  const Table3Row& both = result.rows[2];
  EXPECT_EQ(constant.fails, 0);
  EXPECT_EQ(both.fails, 0);
  EXPECT_GE(both.switches, 1);
  EXPECT_LE(both.time_s.mean, 1.5 * constant.time_s.mean);
  EXPECT_TRUE(minor.fails == 1 || minor.time_s.mean > 2 * both.time_s.mean);
}

// Table III's slow change with both adaptations, the fluorescent source, seed 8: the ball lies on its own shadow,
// which no map labels green; the recognizer must still find it resting on the carpet (the shadow's pixels are
// unlabelled, the carpet beyond them green), else the robot loses the ball in most frames and, once the light
// has dimmed, searches until the time limit (it did: 30 s, docs/results-adaptation.md).
TEST(Table3, TheBallIsReachedUnderASlowChangeWithBothAdaptations) {
  const Table3Result result = one_table3_trial(
      8, 2, {{LightChange::Constant, agent::AdaptMode::None}, {LightChange::Slow, agent::AdaptMode::Both}}, 30);
  ASSERT_EQ(result.rows.size(), 2u);
  const Table3Row& constant = result.rows[0];
  const Table3Row& slow = result.rows[1];
  EXPECT_EQ(constant.fails, 0);
  EXPECT_EQ(slow.fails, 0);
  EXPECT_LE(slow.time_s.mean, 1.3 * constant.time_s.mean);
}

// Table III's slow change (1400 -> 400 lux over the first 5 s, while the robot walks), the fluorescent source,
// seed 9: with Adapt_major alone the start map loses the ball as the light dims and the robot searches until the
// time limit; with both adaptations it reaches the ball as fast as under a constant light. Detect_major flags
// the dimming in neither (no switch, no new light): only Adapt_minor can follow it.
TEST(Table3, ASlowChangeNeedsAdaptMinor) {
  const Table3Result result = one_table3_trial(9, 2,
                                               {{LightChange::Constant, agent::AdaptMode::None},
                                                {LightChange::Slow, agent::AdaptMode::Major},
                                                {LightChange::Slow, agent::AdaptMode::Both}},
                                               30);
  ASSERT_EQ(result.rows.size(), 3u);
  const Table3Row& constant = result.rows[0];
  const Table3Row& major = result.rows[1];
  const Table3Row& both = result.rows[2];
  EXPECT_EQ(constant.fails, 0);
  EXPECT_EQ(major.fails, 1);
  EXPECT_EQ(both.fails, 0);
  EXPECT_LE(both.time_s.mean, 1.3 * constant.time_s.mean);
  EXPECT_GT(both.minor_updates, 0);
  for (const Table3Row* slow : {&major, &both}) EXPECT_EQ(slow->switches + slow->new_illuminations, 0);
}

}  // namespace
}  // namespace autocolor::experiments
