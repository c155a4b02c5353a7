// The localize experiment, small and seeded: the simulated robot walks through random poses localizing with the
// baseline map (trained on simulator ground truth), and at each pose the standstill estimate is compared with
// the true pose. Bounds: twice the paper's hand-labelled means (6.9 cm, 9.2 cm, 7.1°).
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "server/cli/experiments/localize_experiment.hpp"
#include "tests/support/sim_baseline_map.hpp"

namespace autocolor::experiments {
namespace {

TEST(LocalizeExperiment, BaselineMapLocalizesWithinTwiceThePapersHandLabelledError) {
  const scenario::Scenario scenario = scenario::load_scenario(std::string(AUTOCOLOR_SCENARIO_DIR) + "/default.json");
  const color::ColorMap map = test::train_baseline_map(scenario, 30, 1);
  LocalizeExperimentOptions options;
  options.trials = 2;
  options.poses = 3;
  options.seed = 11;
  const LocalizeExperimentResult result = run_localize_experiment(scenario, map, options);
  std::printf("x %.1f +- %.1f cm, y %.1f +- %.1f cm, theta %.1f +- %.1f deg over %zu poses, %zu frames\n",
              result.x_cm.mean, result.x_cm.sd, result.y_cm.mean, result.y_cm.sd, result.theta_deg.mean,
              result.theta_deg.sd, result.samples.size(), result.frames);
  ASSERT_EQ(result.samples.size(), 6u);
  EXPECT_EQ(result.timed_out, 0);
  EXPECT_LE(result.x_cm.mean, 2 * 6.9);
  EXPECT_LE(result.y_cm.mean, 2 * 9.2);
  EXPECT_LE(result.theta_deg.mean, 2 * 7.1);
}

TEST(LocalizeExperiment, SameSeedSameNumbers) {
  const scenario::Scenario scenario = scenario::load_scenario(std::string(AUTOCOLOR_SCENARIO_DIR) + "/default.json");
  const color::ColorMap map = test::train_baseline_map(scenario, 30, 1);
  LocalizeExperimentOptions options;
  options.trials = 1;
  options.poses = 1;
  options.standstill_s = 0.5;
  const LocalizeExperimentResult first = run_localize_experiment(scenario, map, options);
  const LocalizeExperimentResult second = run_localize_experiment(scenario, map, options);
  ASSERT_EQ(first.samples.size(), 1u);
  EXPECT_EQ(first.samples[0].estimate.x, second.samples[0].estimate.x);
  EXPECT_EQ(first.samples[0].truth.y, second.samples[0].truth.y);
  EXPECT_EQ(first.frames, second.frames);
}

TEST(LocalizeExperiment, RefusesBadOptionsAndAMapWhoseLabelsAreNotTheFieldColors) {
  const scenario::Scenario scenario = scenario::load_scenario(std::string(AUTOCOLOR_SCENARIO_DIR) + "/default.json");
  const color::ColorMap map = test::train_baseline_map(scenario, 30, 1);
  std::vector<std::string> names = map.label_names();
  std::swap(names[0], names[1]);  // "white", "green", ...
  const color::ColorMap swapped(map.bits_per_channel(), map.likely_mass(), names, map.models(),
                                {map.table().begin(), map.table().end()});
  LocalizeExperimentOptions options;
  EXPECT_THROW(run_localize_experiment(scenario, swapped, options), std::invalid_argument);
  options.trials = 0;
  EXPECT_THROW(run_localize_experiment(scenario, map, options), std::invalid_argument);
}

}  // namespace
}  // namespace autocolor::experiments
