#include "core/planning/sequence_search.hpp"

#include <random>

#include <gtest/gtest.h>

#include "core/planning/baselines.hpp"
#include "tests/planning/default_field.hpp"
#include "tests/planning/search_models.hpp"
#include "tests/planning/synthetic_moves.hpp"

namespace autocolor::planning {
namespace {

using world::deg_to_rad;

const world::FieldStructure kField = test::default_field();

// Counts that make success rates differ between cells, so the threshold matters.
FeasibilityCounts random_counts(const PoseGrid& grid, std::uint64_t seed) {
  FeasibilityCounts counts(grid);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> cell(0, grid.size() - 1);
  std::uniform_real_distribution<double> rate(0.2, 1.0);
  for (int subset = 0; subset < kPlannedSubsetCount; ++subset)
    for (FieldColor color : kPlannedColors)
      for (int i = 0; i < 40; ++i) {
        const int c = cell(rng);
        const double r = rate(rng);
        for (int attempt = 0; attempt < 5; ++attempt)
          counts.record(grid.centre(c), color, known_from_planned_subset(subset),
                        std::bernoulli_distribution(r)(rng));
      }
  return counts;
}

void expect_same_plan(const SearchResult& a, const SearchResult& b) {
  ASSERT_EQ(a.plan.has_value(), b.plan.has_value());
  if (!a.plan) return;
  ASSERT_EQ(a.plan->steps.size(), b.plan->steps.size());
  for (std::size_t i = 0; i < a.plan->steps.size(); ++i) {
    EXPECT_EQ(a.plan->steps[i].cell, b.plan->steps[i].cell) << "step " << i;
    EXPECT_EQ(a.plan->steps[i].color, b.plan->steps[i].color) << "step " << i;
  }
  EXPECT_EQ(a.plan->cost, b.plan->cost);
  EXPECT_EQ(a.plan->success_probability, b.plan->success_probability);
}

TEST(SequenceSearch, EqualsExhaustiveSearchOnAReducedGrid) {
  const PoseGrid grid(3, 4, 4, 1800, 900);
  const FeasibilityModel geometric = FeasibilityModel::build(kField, grid);
  const FeasibilityModel counted = FeasibilityModel::build(kField, grid, {}, random_counts(grid, 5));
  struct Case {
    const FeasibilityModel* fm;
    double threshold;
    world::Pose2D start;
  };
  const Case cases[] = {{&geometric, 0.5, {0, 0, 0}},
                        {&counted, 0.3, {-2000, 1000, deg_to_rad(-100)}},
                        {&counted, 0.6, {1500, -1200, deg_to_rad(170)}}};
  int compared_with_plans = 0;
  for (const Case& c : cases) {
    const PathEvaluator evaluator(*c.fm, test::synthetic_mem(), {.min_success_probability = c.threshold});
    const SearchResult fast = search_plan(evaluator, c.start), oracle = exhaustive_search(evaluator, c.start);
    expect_same_plan(fast, oracle);
    EXPECT_LT(fast.stats.steps_evaluated, oracle.stats.steps_evaluated / 10);
    compared_with_plans += fast.plan ? 1 : 0;
  }
  EXPECT_GE(compared_with_plans, 2);  // the comparison is not vacuous
}

TEST(SequenceSearch, NeverLearnsPinkFirstOnTheDefaultField) {
  // The default scenario's start poses (mm, mm, degrees).
  const double starts[][3] = {{1376, -522, -93}, {1484, -1155, -9}, {266, 334, -128}, {601, 2, 126},
                              {-2170, 1372, -118}, {1441, 22, 121}, {-1459, -536, -149}, {1282, 102, -106}};
  const PathEvaluator evaluator(test::default_geometric_fm(), test::synthetic_mem(), {});
  for (const auto& s : starts) {
    const SearchResult result = search_plan(evaluator, {s[0], s[1], deg_to_rad(s[2])});
    ASSERT_TRUE(result.plan) << s[0] << ", " << s[1];
    ASSERT_EQ(result.plan->steps.size(), 3u);
    EXPECT_NE(result.plan->steps[0].color, FieldColor::Pink);
    EXPECT_GE(result.plan->success_probability, evaluator.options().min_success_probability);
    // ≈10^9 candidates, of which only a small share is evaluated.
    EXPECT_GT(result.stats.candidate_paths, 1e9);
    EXPECT_LT(result.stats.paths_completed, 1e6);
  }
}

TEST(SequenceSearch, OutputIsDeterministic) {
  const PathEvaluator evaluator(test::default_geometric_fm(), test::synthetic_mem(), {});
  const world::Pose2D start{-800, 400, deg_to_rad(30)};
  expect_same_plan(search_plan(evaluator, start), search_plan(evaluator, start));
  // The whole pipeline from samples: same samples, same model, same plan.
  const MotionErrorModel retrained = MotionErrorModel::train(test::synthetic_moves(2000, 0.1, 11));
  expect_same_plan(search_plan(PathEvaluator(test::default_geometric_fm(), retrained, {}), start),
                   search_plan(evaluator, start));
}

TEST(Baselines, HeuristicAndRandomPlansAreValidAndNoBetterThanTheSearch) {
  const PathEvaluator evaluator(test::default_geometric_fm(), test::synthetic_mem(), {});
  const world::Pose2D start{266, 334, deg_to_rad(-128)};
  const SearchResult best = search_plan(evaluator, start);
  ASSERT_TRUE(best.plan);
  const auto heuristic = heuristic_plan(evaluator, kField, start);
  ASSERT_TRUE(heuristic);
  ASSERT_EQ(heuristic->steps.size(), 3u);
  EXPECT_EQ(heuristic->steps[0].color, FieldColor::Yellow);
  EXPECT_EQ(heuristic->steps[1].color, FieldColor::Pink);
  std::mt19937_64 rng(7), same_rng(7);
  for (int i = 0; i < 20; ++i) {
    const auto random = random_feasible_plan(evaluator, start, rng);
    const auto again = random_feasible_plan(evaluator, start, same_rng);
    ASSERT_TRUE(random && again);
    EXPECT_NE(random->steps[0].color, FieldColor::Pink);  // pink is never feasible first
    EXPECT_EQ(random->steps[2].cell, again->steps[2].cell);
    // A random plan that also clears the threshold cannot have a lower cost than the search's best.
    if (random->success_probability >= evaluator.options().min_success_probability) {
      EXPECT_GE(random->cost, best.plan->cost);
    }
  }
}

}  // namespace
}  // namespace autocolor::planning
