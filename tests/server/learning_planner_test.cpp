// The daemon's learning planner (server/daemon/learning_planner.hpp): the structure-derived plan's poses from
// the field's geometry, and planner models read from the store (or a clear error for bytes that do not read).
#include <cmath>

#include <gtest/gtest.h>

#include "../db/store_fixtures.hpp"
#include "core/learning/structure_plan.hpp"
#include "server/daemon/learning_planner.hpp"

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
