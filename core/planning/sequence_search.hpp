#pragma once
// The search for the motion sequence (paper §V-B3, Algorithm 2 lines 6-8): every path of one pose cell per
// planned color, in every order of the colors (cells³ · 3! ≈ 1.6·10⁹ candidates on the 648-cell grid); of the
// paths whose success probability reaches the threshold, the one with the least final pose error wins.
//
// Branch and bound, exact: a path grows one step at a time in each color order, trying only the cells the FM
// finds feasible for that color and those already known; a partial path is dropped as soon as its probability
// falls below the threshold or its cost exceeds the best complete path's (both only worsen as it grows, see
// path_evaluation.hpp). Children are tried cheapest first, so a good bound is found early. Ties in cost go to
// the first path in (color order, cell, cell, cell) order — the same path exhaustive_search() picks.

#include <cstddef>
#include <optional>

#include "core/planning/path_evaluation.hpp"

namespace autocolor::planning {

struct SearchStats {
  double candidate_paths = 0;        // cells^depth · depth!: what an exhaustive search would evaluate
  std::size_t steps_evaluated = 0;   // MEM + FM evaluations of one step
  std::size_t paths_completed = 0;   // paths evaluated to their last step
};

struct SearchResult {
  std::optional<Plan> plan;  // nothing when no path reaches the success threshold
  SearchStats stats;
};

SearchResult search_plan(const PathEvaluator& evaluator, const world::Pose2D& start);
// From a replan's start: the planned colors not yet known, in each of their orders, on the cells it allows.
// Throws std::invalid_argument when every planned color is known.
SearchResult search_plan(const PathEvaluator& evaluator, const PlanStart& start);

// Every path over every cell (feasible or not) in every order: the oracle for search_plan on small grids.
SearchResult exhaustive_search(const PathEvaluator& evaluator, const world::Pose2D& start);

}  // namespace autocolor::planning
