#include "core/planning/baselines.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autocolor::planning {

namespace {

// A pose `standoff_mm` from the object towards the field's centre, facing it.
world::Pose2D facing_pose(const world::FieldObject& object, double standoff_mm) {
  const double distance = object.position.norm();
  const Eigen::Vector2d towards_centre =
      distance > 1e-9 ? Eigen::Vector2d(-object.position / distance) : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d at = object.position + std::min(standoff_mm, distance) * towards_centre;
  return {at.x(), at.y(), std::atan2(-towards_centre.y(), -towards_centre.x())};
}

}  // namespace

std::optional<Plan> heuristic_plan(const PathEvaluator& evaluator, const world::FieldStructure& field,
                                   const PlanStart& start, const HeuristicOptions& options) {
  std::vector<std::pair<world::Pose2D, FieldColor>> steps;
  ColorSet known = start.known;
  world::Pose2D here = start.pose;
  const PoseGrid& grid = evaluator.feasibility().grid();
  for (FieldColor color : options.order) {
    if (known.contains(color)) continue;
    std::optional<world::Pose2D> chosen;
    double nearest = std::numeric_limits<double>::infinity();
    for (const world::FieldObject& object : field.objects) {
      for (int band = 0; band < static_cast<int>(object.bands.size()); ++band) {
        if (object.bands[static_cast<std::size_t>(band)].color != color || !band_offers_color(object, band, known))
          continue;
        const world::Pose2D pose = facing_pose(object, options.standoff_mm);
        if (!start.allows(grid.cell_of(pose), color, grid)) continue;
        const double distance = std::hypot(pose.x - here.x, pose.y - here.y);
        if (distance < nearest) {
          nearest = distance;
          chosen = pose;
        }
      }
    }
    if (!chosen) return std::nullopt;
    steps.emplace_back(*chosen, color);
    here = *chosen;
    known = known.with(color);
  }
  return evaluator.evaluate(start, steps);
}

std::optional<Plan> random_feasible_plan(const PathEvaluator& evaluator, const PlanStart& start,
                                         std::mt19937_64& rng) {
  std::vector<FieldColor> remaining = start.unknown_planned();
  std::vector<std::pair<world::Pose2D, FieldColor>> steps;
  ColorSet known = start.known;
  const FeasibilityModel& feasibility = evaluator.feasibility();
  const auto allowed_cells = [&](FieldColor color) {
    std::vector<int> cells;
    for (int cell : feasibility.feasible_cells(color, known))
      if (start.allows(cell, color, feasibility.grid())) cells.push_back(cell);
    return cells;
  };
  while (!remaining.empty()) {
    std::vector<FieldColor> learnable;
    for (FieldColor color : remaining)
      if (!allowed_cells(color).empty()) learnable.push_back(color);
    if (learnable.empty()) return std::nullopt;
    const FieldColor color = learnable[std::uniform_int_distribution<std::size_t>(0, learnable.size() - 1)(rng)];
    const std::vector<int> cells = allowed_cells(color);
    const int cell = cells[std::uniform_int_distribution<std::size_t>(0, cells.size() - 1)(rng)];
    steps.emplace_back(feasibility.grid().centre(cell), color);
    known = known.with(color);
    remaining.erase(std::find(remaining.begin(), remaining.end(), color));
  }
  return evaluator.evaluate(start, steps);
}

}  // namespace autocolor::planning
