// Plans from a replan's start (PlanStart): the colors not yet known, none at a failed step's cell for its color.

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "core/planning/baselines.hpp"
#include "core/planning/sequence_search.hpp"
#include "tests/planning/default_field.hpp"
#include "tests/planning/search_models.hpp"

namespace autocolor::planning {
namespace {

using world::deg_to_rad;

const world::FieldStructure kField = test::default_field();

const ColorSet kYellowKnown = kKnownBeforeMoving.with(FieldColor::Yellow);

// The brute-force oracle for two colors left: every cell for each, in both orders, ties broken as the search's
// (cost, order, cells); returns {order's first color, first cell, second cell} or nothing.
std::optional<std::tuple<FieldColor, int, int>> best_two_step(const PathEvaluator& evaluator, const PlanStart& start) {
  const PoseGrid& grid = evaluator.feasibility().grid();
  const double threshold = evaluator.options().min_success_probability;
  const FieldColor orders[2][2] = {{FieldColor::Pink, FieldColor::Blue}, {FieldColor::Blue, FieldColor::Pink}};
  std::optional<std::tuple<double, int, int, int>> best;  // cost, order, cell, cell
  for (int o = 0; o < 2; ++o)
    for (int c0 = 0; c0 < grid.size(); ++c0) {
      if (!start.allows(c0, orders[o][0], grid)) continue;
      const PathState s1 = evaluator.step(evaluator.start(start), grid.centre(c0), orders[o][0]);
      for (int c1 = 0; c1 < grid.size(); ++c1) {
        if (!start.allows(c1, orders[o][1], grid)) continue;
        const PathState s2 = evaluator.step(s1, grid.centre(c1), orders[o][1]);
        if (s2.probability < threshold || s2.probability == 0) continue;
        const std::tuple<double, int, int, int> candidate{evaluator.cost(s2.error), o, c0, c1};
        if (!best || candidate < *best) best = candidate;
      }
    }
  if (!best) return std::nullopt;
  return std::tuple{orders[std::get<1>(*best)][0], std::get<2>(*best), std::get<3>(*best)};
}

TEST(ReplanSearch, PlansTheColorsLeftAvoidingTheFailedCellAsABruteForceDoes) {
  const PoseGrid grid(3, 4, 4, 1800, 900);
  const FeasibilityModel fm = FeasibilityModel::build(kField, grid);
  const PathEvaluator evaluator(fm, test::synthetic_mem(), {});
  const world::Pose2D believed{-900, 600, deg_to_rad(40)};
  const SearchResult unrestricted = search_plan(evaluator, PlanStart(believed, kYellowKnown, {}));
  ASSERT_TRUE(unrestricted.plan);
  ASSERT_EQ(unrestricted.plan->steps.size(), 2u);
  const auto pink_step = std::find_if(unrestricted.plan->steps.begin(), unrestricted.plan->steps.end(),
                                      [](const PlanStep& step) { return step.color == FieldColor::Pink; });
  ASSERT_NE(pink_step, unrestricted.plan->steps.end());

  // Pink failed at the cell the unrestricted plan chose for it.
  const PlanStart after_failure(believed, kYellowKnown, {{pink_step->target, FieldColor::Pink}});
  const SearchResult replanned = search_plan(evaluator, after_failure);
  const auto oracle = best_two_step(evaluator, after_failure);
  ASSERT_TRUE(replanned.plan && oracle);
  ASSERT_EQ(replanned.plan->steps.size(), 2u);
  EXPECT_EQ(replanned.plan->steps[0].color, std::get<0>(*oracle));
  EXPECT_EQ(replanned.plan->steps[0].cell, std::get<1>(*oracle));
  EXPECT_EQ(replanned.plan->steps[1].cell, std::get<2>(*oracle));
  for (const PlanStep& step : replanned.plan->steps) {
    EXPECT_NE(step.color, FieldColor::Yellow);
    if (step.color == FieldColor::Pink) {
      EXPECT_NE(step.cell, pink_step->cell);
    }
  }
  // Two colors over the cells in both orders: cells² · 2 candidates.
  EXPECT_EQ(replanned.stats.candidate_paths, 2.0 * grid.size() * grid.size());
}

TEST(ReplanSearch, AStartWithNothingLeftToPlanIsRefused) {
  const PathEvaluator evaluator(test::default_geometric_fm(), test::synthetic_mem(), {});
  const ColorSet all = kYellowKnown.with(FieldColor::Pink).with(FieldColor::Blue);
  EXPECT_THROW(search_plan(evaluator, PlanStart({0, 0, 0}, all, {})), std::invalid_argument);
}

TEST(ReplanBaselines, TheHeuristicFacesTheNextNearestObjectAndRandomPlansAvoidTheFailedCell) {
  const PathEvaluator evaluator(test::default_geometric_fm(), test::synthetic_mem(), {});
  const world::Pose2D start{266, 334, deg_to_rad(-128)};
  const auto first = heuristic_plan(evaluator, kField, start);
  ASSERT_TRUE(first);
  const PlanStep& yellow = first->steps.front();
  const PlanStep& blue = first->steps.back();
  ASSERT_EQ(yellow.color, FieldColor::Yellow);
  ASSERT_EQ(blue.color, FieldColor::Blue);
  const PlanStart after_failure(start, kKnownBeforeMoving, {{yellow.target, FieldColor::Yellow}});
  // Before anything is known only the goal offers yellow (the structure rule): nowhere else to face.
  EXPECT_FALSE(heuristic_plan(evaluator, kField, after_failure));

  // Blue failed where the first plan faced it: the heuristic faces the other object that offers blue.
  const ColorSet yellow_and_pink = kYellowKnown.with(FieldColor::Pink);
  const auto again = heuristic_plan(evaluator, kField, PlanStart(start, yellow_and_pink, {{blue.target, FieldColor::Blue}}));
  ASSERT_TRUE(again);
  ASSERT_EQ(again->steps.size(), 1u);
  EXPECT_EQ(again->steps.front().color, FieldColor::Blue);
  EXPECT_NE(again->steps.front().cell, blue.cell);
  // Another object: the facing poses lie metres apart.
  EXPECT_GT(std::hypot(again->steps.front().target.x - blue.target.x, again->steps.front().target.y - blue.target.y), 1000);

  // Replanned with yellow learned on the way back: only pink and blue are planned.
  const auto rest = heuristic_plan(evaluator, kField, PlanStart(start, kYellowKnown, {}));
  ASSERT_TRUE(rest);
  ASSERT_EQ(rest->steps.size(), 2u);
  EXPECT_EQ(rest->steps[0].color, FieldColor::Pink);
  EXPECT_EQ(rest->steps[1].color, FieldColor::Blue);

  // Each seed's random plan with its own yellow cell failed: the same draws pick another.
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    std::mt19937_64 rng(seed), same_rng(seed);
    const auto unrestricted = random_feasible_plan(evaluator, start, rng);
    ASSERT_TRUE(unrestricted);
    const PlanStep& drawn = *std::find_if(unrestricted->steps.begin(), unrestricted->steps.end(),
                                          [](const PlanStep& step) { return step.color == FieldColor::Yellow; });
    const auto redrawn =
        random_feasible_plan(evaluator, PlanStart(start, kKnownBeforeMoving, {{drawn.target, FieldColor::Yellow}}), same_rng);
    ASSERT_TRUE(redrawn);
    for (const PlanStep& step : redrawn->steps)
      if (step.color == FieldColor::Yellow) {
        EXPECT_NE(step.cell, drawn.cell) << "seed " << seed;
      }
  }
}

}  // namespace
}  // namespace autocolor::planning
