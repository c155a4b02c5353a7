#pragma once
// Between the planner (core/planning) and a learning session: a plan's steps as the session walks them, and a
// failed step's replan request as the planner's start.

#include <vector>

#include "core/learning/learning_session.hpp"
#include "core/planning/path_evaluation.hpp"

namespace autocolor::learning {

std::vector<LearningStep> learning_steps(const planning::Plan& plan);

// From the request's belief, with its learned colors, excluding its failed steps' cells for their colors.
planning::PlanStart plan_start(const ReplanRequest& request);

}  // namespace autocolor::learning
