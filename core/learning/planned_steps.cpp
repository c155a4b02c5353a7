#include "core/learning/planned_steps.hpp"

#include <utility>

namespace autocolor::learning {

std::vector<LearningStep> learning_steps(const planning::Plan& plan) {
  std::vector<LearningStep> steps;
  for (const planning::PlanStep& step : plan.steps) steps.push_back({step.target, step.color});
  return steps;
}

planning::PlanStart plan_start(const ReplanRequest& request) {
  planning::ColorSet known;
  for (FieldColor color : request.known) known = known.with(color);
  std::vector<std::pair<world::Pose2D, FieldColor>> failed;
  for (const LearningStep& step : request.failed) failed.emplace_back(step.target, step.color);
  return {request.believed, known, std::move(failed)};
}

}  // namespace autocolor::learning
