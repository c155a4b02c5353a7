#pragma once
// The plans the global search is compared with (Table I).
//
// Heuristic (the authors' earlier work [7]): a fixed, human-chosen order — yellow, then pink, then blue — each
// learned from a pose facing the nearest object that offers the color (by the structure rule, given what is
// known by then), `standoff_mm` in front of it towards the field's centre. The heuristic knows nothing of the
// motion error; its poses need not lie on the cell grid.
// Random: at each step a uniformly random color among those not yet learned that the FM finds feasible
// anywhere given what is known by then, and a uniformly random cell among its feasible ones.

#include <array>
#include <optional>
#include <random>

#include "core/planning/path_evaluation.hpp"
#include "core/world/field.hpp"

namespace autocolor::planning {

struct HeuristicOptions {
  std::array<FieldColor, 3> order = {FieldColor::Yellow, FieldColor::Pink, FieldColor::Blue};
  double standoff_mm = 1200;
};

// Both plan the colors `start` does not know, on the cells it allows (a replan's start excludes the failed steps'
// cells for their colors: the heuristic then faces the nearest other object offering the color).
// Nothing when some color of the order has no object offering it.
std::optional<Plan> heuristic_plan(const PathEvaluator& evaluator, const world::FieldStructure& field,
                                   const PlanStart& start, const HeuristicOptions& options = {});

// Nothing when at some step no remaining color has a feasible cell.
std::optional<Plan> random_feasible_plan(const PathEvaluator& evaluator, const PlanStart& start, std::mt19937_64& rng);

}  // namespace autocolor::planning
