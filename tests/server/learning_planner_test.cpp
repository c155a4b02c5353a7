// The daemon's learning planner (server/daemon/learning_planner.hpp): the structure-derived plan's poses from
// the field's geometry, the global planner's replan after a failed step, and planner models read from the store (or a
// clear error for bytes that do not read).
#include <cmath>

#include <gtest/gtest.h>

#include "../db/store_fixtures.hpp"
#include "core/learning/structure_plan.hpp"
#include "server/daemon/learning_planner.hpp"
#include "tests/planning/default_field.hpp"
#include "tests/planning/synthetic_moves.hpp"

namespace autocolor::daemon {
namespace {

using color::FieldColor;

world::FieldStructure three_object_field() {
  world::FieldStructure field;
  const auto object = [](const char* id, double x, double y) {
    world::FieldObject o;
    o.id = id;
    o.position = {x, y};
    return o;
  };
  field.objects = {object("goal-yellow", 2700, 0), object("beacon-pink-yellow", 1350, 1950),
                   object("beacon-pink-blue", -1350, 1950)};
  return field;
}

TEST(DaemonLearningPlanner, StructurePlanStandsOffEachObjectTowardsTheCentreAndFacesIt) {
  const world::FieldStructure field = three_object_field();
  const auto steps = learning::structure_plan(field);
  ASSERT_EQ(steps.size(), 3u);
  const FieldColor colors[] = {FieldColor::Yellow, FieldColor::Pink, FieldColor::Blue};
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Eigen::Vector2d object = field.objects[i].position;
    const Eigen::Vector2d at = steps[i].target.position();
    EXPECT_EQ(steps[i].color, colors[i]);
    EXPECT_NEAR((object - at).norm(), 1100, 1e-9);                       // 1.1 m away
    EXPECT_NEAR(at.norm(), object.norm() - 1100, 1e-9);                  // on the line to the centre
    const double facing = std::atan2(object.y() - at.y(), object.x() - at.x());
    EXPECT_NEAR(std::remainder(steps[i].target.theta - facing, 2 * M_PI), 0, 1e-12);  // looking at it
  }
  EXPECT_NEAR(steps[0].target.x, 1600, 1e-9);
  EXPECT_NEAR(steps[0].target.y, 0, 1e-9);
}

TEST(DaemonLearningPlanner, WithoutModelsEveryPlanIsStructureDerivedAndSaysWhy) {
  const LearningPlanner planner(three_object_field(), std::nullopt);
  EXPECT_FALSE(planner.has_models());
  const LearningPlan plan = planner.plan({0, 0, 0});
  EXPECT_EQ(plan.steps.size(), 3u);
  EXPECT_EQ(plan.success_probability, -1);
  EXPECT_NE(plan.method.find("no trained planner models"), std::string::npos) << plan.method;
}

TEST(DaemonLearningPlanner, AFailedStepIsReplannedByTheGlobalPlannerOnlyWithModels) {
  const world::FieldStructure field = planning::test::default_field();
  const planning::PoseGrid grid = planning::PoseGrid::over_play_area(field.play_length_mm, field.play_width_mm);
  const LearningPlanner planner(field, PlannerModels{planning::MotionErrorModel::train(planning::test::synthetic_moves(500, 0.1, 3)),
                                                     planning::FeasibilityCounts(grid), "test"});
  const world::Pose2D start{266, 334, world::deg_to_rad(-128)};
  const LearningPlan first = planner.plan(start);
  ASSERT_EQ(first.steps.size(), 3u);
  ASSERT_NE(first.method.find("global planner"), std::string::npos) << first.method;
  // The first step learned, the second failed: the rest from where it failed, elsewhere for that color.
  const learning::LearningStep& failed = first.steps[1];
  const learning::ReplanRequest request{failed.target, {FieldColor::Green, FieldColor::White, first.steps[0].color}, {failed}};
  const std::optional<LearningPlan> again = planner.replan(request);
  ASSERT_TRUE(again);
  ASSERT_EQ(again->steps.size(), 2u);
  EXPECT_NE(again->method.find("global planner"), std::string::npos) << again->method;
  for (const learning::LearningStep& step : again->steps) {
    EXPECT_NE(step.color, first.steps[0].color);
    if (step.color == failed.color) {
      EXPECT_NE(grid.cell_of(step.target), grid.cell_of(failed.target));
    }
  }
  EXPECT_FALSE(LearningPlanner(field, std::nullopt).replan(request)) << "no models: the session goes on as planned";
}

TEST(DaemonLearningPlanner, AFieldWithoutTheObjectsIsABadInputNamingTheObject) {
  world::FieldStructure field = three_object_field();
  field.objects.pop_back();
  try {
    learning::structure_plan(field);
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("beacon-pink-blue"), std::string::npos) << error.what();
  }
}

TEST(DaemonLearningPlanner, StoredModelsAreFoundByScenarioAndGarbledOnesNameTheStore) {
  db::testing::TempFolder folder;
  db::Store store(folder.file("store.sqlite"));
  EXPECT_FALSE(load_planner_models(store, "default"));
  const std::string text = "not a model";
  const std::vector<std::uint8_t> bytes(text.begin(), text.end());
  store.put_planner_model({db::PlannerModelKind::MotionError, "default", 1, bytes, 0});
  EXPECT_FALSE(load_planner_models(store, "default")) << "the FM is missing: no models";
  store.put_planner_model({db::PlannerModelKind::Feasibility, "default", 1, bytes, 0});
  EXPECT_FALSE(load_planner_models(store, "other"));
  try {
    load_planner_models(store, "default");
    FAIL() << "no error";
  } catch (const PlannerModelError& error) {
    EXPECT_NE(std::string(error.what()).find("store.sqlite (scenario 'default')"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace autocolor::daemon
