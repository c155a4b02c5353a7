#include "core/planning/path_evaluation.hpp"

#include <algorithm>
#include <cmath>

namespace autocolor::planning {

std::string PathOptions::validation_error() const {
  if (!(min_success_probability >= 0 && min_success_probability <= 1)) return "min_success_probability must lie in [0, 1]";
  if (!(heading_weight_mm_per_rad >= 0)) return "heading_weight_mm_per_rad must not be negative";
  return {};
}

bool PlanStart::allows(int cell, FieldColor color, const PoseGrid& grid) const {
  return std::none_of(failed.begin(), failed.end(), [&](const std::pair<world::Pose2D, FieldColor>& tried) {
    return tried.second == color && grid.cell_of(tried.first) == cell;
  });
}

std::vector<FieldColor> PlanStart::unknown_planned() const {
  std::vector<FieldColor> unknown;
  for (FieldColor color : kPlannedColors)
    if (!known.contains(color)) unknown.push_back(color);
  return unknown;
}

PathEvaluator::PathEvaluator(const FeasibilityModel& feasibility, const MotionErrorModel& motion_error,
                             const PathOptions& options)
    : feasibility_(feasibility), motion_error_(motion_error), options_(options) {}

double PathEvaluator::cost(const PoseError& error) const {
  return std::hypot(error.x_mm, error.y_mm) + options_.heading_weight_mm_per_rad * error.theta_rad;
}

const std::vector<Eigen::Vector2d>& PathEvaluator::waypoints(const world::Pose2D& from, const world::Pose2D& to) const {
  const std::array<long, 4> key{std::lround(from.x), std::lround(from.y), std::lround(to.x), std::lround(to.y)};
  auto found = routes_.find(key);
  if (found == routes_.end())
    found = routes_.emplace(key, feasibility_.router().waypoints(from.position(), to.position())).first;
  return found->second;
}

PathState PathEvaluator::step(const PathState& from, const world::Pose2D& target, FieldColor color,
                              double* step_probability) const {
  PathState next;
  next.believed = target;
  next.error = from.error;
  world::Pose2D leg_start = from.believed;
  for (const world::Pose2D& end : world::leg_ends(waypoints(from.believed, target), target)) {
    const PoseError added = motion_error_.predict(world::between(end, leg_start), from.known);
    next.error = {std::hypot(next.error.x_mm, added.x_mm), std::hypot(next.error.y_mm, added.y_mm),
                  std::hypot(next.error.theta_rad, added.theta_rad)};
    leg_start = end;
  }
  next.known = from.known.with(color);

  const PoseGrid& grid = feasibility_.grid();
  const auto at = [&](const world::Pose2D& offset) {
    return feasibility_.probability(grid.cell_of(world::compose(target, offset)), color, from.known);
  };
  const PoseError& e = next.error;
  double probability = at({});
  for (const world::Pose2D& offset : {world::Pose2D{e.x_mm, 0, 0}, world::Pose2D{-e.x_mm, 0, 0},
                                      world::Pose2D{0, e.y_mm, 0}, world::Pose2D{0, -e.y_mm, 0},
                                      world::Pose2D{0, 0, e.theta_rad}, world::Pose2D{0, 0, -e.theta_rad}}) {
    if (probability == 0) break;
    probability = std::min(probability, at(offset));
  }
  next.probability = from.probability * probability;
  if (step_probability) *step_probability = probability;
  return next;
}

Plan PathEvaluator::evaluate(const PlanStart& from, const std::vector<std::pair<world::Pose2D, FieldColor>>& steps) const {
  Plan plan;
  PathState state = start(from);
  for (const auto& [target, color] : steps) {
    PlanStep planned;
    state = step(state, target, color, &planned.success_probability);
    planned.color = color;
    planned.cell = feasibility_.grid().cell_of(target);
    planned.target = target;
    planned.expected_error = state.error;
    plan.steps.push_back(planned);
  }
  plan.success_probability = state.probability;
  plan.cost = cost(state.error);
  return plan;
}

}  // namespace autocolor::planning
