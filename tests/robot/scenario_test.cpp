#include "robot/scenario/scenario.hpp"

#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace autocolor::scenario {
namespace {

using ::testing::HasSubstr;

const std::string kMinimal = R"({
  "name": "minimal", "seed": 7,
  "objects": [
    {"id": "b", "kind": "beacon", "position": [1350, 1950], "radius_mm": 50,
     "bands": [{"color": "yellow", "bottom_mm": 200, "top_mm": 300}, {"color": "pink", "bottom_mm": 300, "top_mm": 400}]},
    {"id": "g", "kind": "goal", "position": [2850, 0], "width_mm": 800, "depth_mm": 300, "height_mm": 300,
     "facing_deg": 180, "color": "yellow"}
  ],
  "start_poses": [[0, 0, 90]]
})";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(Scenario, EveryShippedScenarioLoadsWithEnoughStartPoses) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(AUTOCOLOR_SCENARIO_DIR)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    const Scenario scenario = load_scenario(entry.path());
    ++count;
    EXPECT_EQ(scenario.name, entry.path().stem().string());
    EXPECT_GE(scenario.start_poses.size(), 15u);  // Table I: 15 starts per configuration
    // The paper's six landmarks: four two-colored beacons and two goals, each beacon pink with yellow or blue.
    int beacons = 0, goals = 0;
    for (const world::FieldObject& object : scenario.field.objects) {
      if (object.kind == world::ObjectKind::Beacon) {
        ++beacons;
        EXPECT_TRUE(object.has_color(color::FieldColor::Pink)) << object.id;
        EXPECT_FALSE(scenario.field.on_carpet(object.position) && std::abs(object.position.y()) < 1800 &&
                     std::abs(object.position.x()) < 2700)
            << object.id << " stands inside the playing area";
      }
      if (object.kind == world::ObjectKind::Goal) ++goals;
    }
    EXPECT_EQ(beacons, 4);
    EXPECT_EQ(goals, 2);
    EXPECT_EQ(scenario.field.objects_with_color(color::FieldColor::Yellow).size(), 3u);
    EXPECT_EQ(scenario.field.objects_with_color(color::FieldColor::Blue).size(), 3u);
  }
  EXPECT_EQ(count, 26);  // default, challenge-1 … challenge-6 and the held-out heldout-1 … heldout-19
}

TEST(Scenario, ParsesObjectsPosesAndDefaults) {
  const Scenario scenario = parse_scenario(kMinimal, "minimal.json");
  EXPECT_EQ(scenario.seed, 7u);
  ASSERT_EQ(scenario.field.objects.size(), 2u);
  const world::FieldObject& beacon = scenario.field.objects[0];
  EXPECT_EQ(beacon.kind, world::ObjectKind::Beacon);
  EXPECT_DOUBLE_EQ(beacon.top_mm(), 400);
  EXPECT_TRUE(beacon.is_landmark);
  const world::FieldObject& goal = scenario.field.objects[1];
  EXPECT_NEAR(goal.facing_rad, std::numbers::pi, 1e-12);
  EXPECT_DOUBLE_EQ(goal.top_mm(), 300);
  EXPECT_NEAR(scenario.start_poses[0].theta, std::numbers::pi / 2, 1e-12);
  EXPECT_EQ(scenario.field.line_segments.size(), 11u);  // standard lines by default
  EXPECT_DOUBLE_EQ(scenario.lighting.at(0).lux, 1000);
}

TEST(Scenario, LightingSchedulesStepAndRampInMired) {
  const LightingSchedule schedule({{0, {1000, 3500}, Transition::Step},
                                   {10, {400, 2300}, Transition::Step},
                                   {30, {1600, 4000}, Transition::Ramp}});
  EXPECT_DOUBLE_EQ(schedule.at(-1).lux, 1000);
  EXPECT_DOUBLE_EQ(schedule.at(9.99).lux, 1000);
  EXPECT_DOUBLE_EQ(schedule.at(10).lux, 400);
  EXPECT_DOUBLE_EQ(schedule.at(20).lux, 1000);  // halfway up the ramp
  // Halfway in mired: 1e6 / ((1e6/2300 + 1e6/4000) / 2).
  EXPECT_NEAR(schedule.at(20).cct_k, 2.0 / (1.0 / 2300 + 1.0 / 4000), 1e-9);
  EXPECT_DOUBLE_EQ(schedule.at(100).cct_k, 4000);
  EXPECT_THROW(LightingSchedule({}), std::invalid_argument);
  EXPECT_THROW(LightingSchedule({{0, {0, 3500}, Transition::Step}}), std::invalid_argument);
}

struct BadCase {
  std::string from, to, message;
};

TEST(Scenario, ErrorsNameTheFileAndTheField) {
  const std::vector<BadCase> cases = {
      {"[1350, 1950]", "[1350]", "minimal.json: objects[0].position: expected [x, y] in mm"},
      {"\"kind\": \"goal\"", "\"kind\": \"gate\"", "objects[1].kind: unknown kind \"gate\""},
      {"\"color\": \"yellow\"}", "\"color\": \"purple\"}", "objects[1].color: unknown color \"purple\""},
      {"\"radius_mm\": 50,", "", "objects[0]: missing \"radius_mm\" for this kind"},
      {"\"top_mm\": 400", "\"top_mm\": 250", "objects[0].bands[1]: expected 0 <= bottom_mm < top_mm"},
      {"\"id\": \"g\"", "\"id\": \"b\"", "objects[1].id: duplicate id \"b\""},
      {"[[0, 0, 90]]", "[[0, 0]]", "start_poses[0]: expected [x_mm, y_mm, theta_deg]"},
      {"[[0, 0, 90]]", "[[5000, 0, 90]]", "start_poses[0]: the start pose lies off the carpet"},
      {"[[0, 0, 90]]", "[[0, 0, 90], [2650, 0, 180]]",
       "start_poses[1]: the start pose lies within 110 mm of a goal, beacon or robot"},  // 50 mm from the goal's mouth
      {"[[0, 0, 90]]", "[]", "start_poses: expected at least one start pose"},
      {"\"seed\": 7", "\"seed\": -7", "seed: expected a non-negative integer"},
      {"\"seed\": 7", "\"seed\": 7, \"colour\": 1", "(top level): unknown key \"colour\""},
      {"\"seed\": 7", "\"seed\": 7, \"lighting\": {\"keyframes\": [{\"time_s\": 0, \"lux\": 500, \"cct_k\": 900}]}",
       "lighting.keyframes[0].cct_k: expected a color temperature in 1500..10000 K"},
      {"\"seed\": 7", "\"seed\": 7, \"clutter\": [{\"id\": \"c\", \"position\": [0, 0], \"width_mm\": 1, \"depth_mm\": 1, "
                      "\"height_mm\": 1, \"reflectance\": [0.1, 0.1, 0.1]}]",
       "clutter[0].position: clutter must stand off the carpet"},
  };
  for (const BadCase& bad : cases) {
    SCOPED_TRACE(bad.message);
    try {
      parse_scenario(replaced(kMinimal, bad.from, bad.to), "minimal.json");
      ADD_FAILURE() << "no error";
    } catch (const ScenarioError& error) {
      EXPECT_THAT(error.what(), HasSubstr(bad.message));
    }
  }
  EXPECT_THROW(parse_scenario("{not json", "x.json"), ScenarioError);
  EXPECT_THROW(load_scenario("/nonexistent/scenario.json"), ScenarioError);
}

}  // namespace
}  // namespace autocolor::scenario
