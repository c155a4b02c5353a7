// A planned step that fails has the rest planned again from where the robot then stands (learning::Replanner):
// on the default field, a yellow step whose target faces away from every yellow band.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/learning/learning_session.hpp"
#include "core/learning/structure_plan.hpp"
#include "robot/sim/simulated_robot.hpp"
#include "tests/learning/simulated_scenes.hpp"

namespace autocolor::learning {
namespace {

struct Replanned {
  SessionResult session;
  std::vector<ReplanRequest> requests;
};

// `first` alone as the plan; `replan_with` (when not empty) is what every replan returns.
Replanned run_with(const LearningStep& first, const std::vector<LearningStep>* replan_with) {
  const scenario::Scenario& scene = test::default_scenario();
  sim::SimulatedRobot robot(scene);
  DeadReckoning tracker(robot);
  std::mt19937_64 rng(8);
  Replanned result;
  const Replanner replan = [&](const ReplanRequest& request) {
    result.requests.push_back(request);
    return *replan_with;
  };
  result.session = run_learning_session(robot, scene.field, scene.start_poses.at(0), {&first, 1}, tracker, {}, rng, {},
                                        replan_with ? replan : Replanner{});
  return result;
}

std::vector<const StepOutcome*> planned_steps(const SessionResult& session) {
  std::vector<const StepOutcome*> planned;
  for (const StepOutcome& step : session.steps)
    if (!step.scanned) planned.push_back(&step);
  return planned;
}

class Replanning : public ::testing::Test {
 protected:
  const LearningStep facing = structure_plan(test::default_scenario().field).front();
  // The same place turned round: the goal is behind the robot, there and nearby.
  const LearningStep turned_away{{facing.target.x, facing.target.y, world::normalize_angle(facing.target.theta + std::numbers::pi)},
                                 FieldColor::Yellow};
};

TEST_F(Replanning, AFailedStepIsPlannedAgainFromWhereTheRobotStandsAndLearnsThere) {
  ASSERT_EQ(facing.color, FieldColor::Yellow);
  const std::vector<LearningStep> good = {facing};
  const Replanned run = run_with(turned_away, &good);
  ASSERT_EQ(run.requests.size(), 1u);
  const ReplanRequest& request = run.requests.front();
  ASSERT_EQ(request.failed.size(), 1u);
  EXPECT_EQ(request.failed.front().color, FieldColor::Yellow);
  EXPECT_EQ(request.failed.front().target.theta, turned_away.target.theta);
  // The scanned colors are known, yellow is not.
  EXPECT_EQ(request.known, (std::vector<FieldColor>{FieldColor::Green, FieldColor::White}));
  // Asked from where the robot believes it stands: by the failed target (within the arrival tolerance).
  EXPECT_LE(std::hypot(request.believed.x - turned_away.target.x, request.believed.y - turned_away.target.y),
            SessionOptions{}.arrival_tolerance_mm);

  const std::vector<const StepOutcome*> planned = planned_steps(run.session);
  ASSERT_EQ(planned.size(), 2u);
  EXPECT_FALSE(planned[0]->learned);
  EXPECT_NE(planned[0]->rejection, Rejection::None) << planned[0]->message;
  EXPECT_EQ(planned[0]->replan, 0);
  EXPECT_TRUE(planned[1]->learned) << planned[1]->message;
  EXPECT_EQ(planned[1]->replan, 1);
  EXPECT_TRUE(run.session.colors.knows(FieldColor::Yellow));
}

TEST_F(Replanning, StopsAfterMaxReplansAndRunsOpenLoopWithoutAReplanner) {
  const std::vector<LearningStep> same_again = {turned_away};
  const Replanned stubborn = run_with(turned_away, &same_again);
  const int max_replans = SessionOptions{}.max_replans;
  ASSERT_EQ(static_cast<int>(stubborn.requests.size()), max_replans);
  EXPECT_EQ(stubborn.requests.back().failed.size(), static_cast<std::size_t>(max_replans));
  const std::vector<const StepOutcome*> planned = planned_steps(stubborn.session);
  ASSERT_EQ(static_cast<int>(planned.size()), 1 + max_replans);
  EXPECT_TRUE(std::none_of(planned.begin(), planned.end(), [](const StepOutcome* step) { return step->learned; }));

  const Replanned open_loop = run_with(turned_away, nullptr);
  EXPECT_EQ(planned_steps(open_loop.session).size(), 1u);
  EXPECT_FALSE(open_loop.session.colors.knows(FieldColor::Yellow));
}

TEST(ReplanningOptions, ANegativeReplanCountIsRefused) {
  const scenario::Scenario& scene = test::default_scenario();
  sim::SimulatedRobot robot(scene);
  DeadReckoning tracker(robot);
  std::mt19937_64 rng(1);
  SessionOptions options;
  options.max_replans = -1;
  EXPECT_THROW(run_learning_session(robot, scene.field, scene.start_poses.at(0), {}, tracker, options, rng),
               std::invalid_argument);
}

}  // namespace
}  // namespace autocolor::learning
