// The planner's stages: MEM training on 2000 moves (target ≤ 2 s) beside a linear least-squares fit of the same
// data (the simplest model it must beat), and the plan search on the full 648-cell grid (target ≤ 1 s) beside
// the exhaustive oracle on a 48-cell grid, and a replan's search for the two colors a failed step leaves.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>

#include "core/planning/baselines.hpp"
#include "core/planning/sequence_search.hpp"
#include "tests/planning/default_field.hpp"
#include "tests/planning/synthetic_moves.hpp"

namespace autocolor::planning {
namespace {

const std::vector<MoveSample>& training_moves() {
  static const std::vector<MoveSample> moves = test::synthetic_moves(2000, 0.1, 21);
  return moves;
}

const MotionErrorModel& trained() {
  static const MotionErrorModel model = MotionErrorModel::train(training_moves());
  return model;
}

void BM_MemTrainRprop2000(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(MotionErrorModel::train(training_moves()));
}
BENCHMARK(BM_MemTrainRprop2000)->Unit(benchmark::kMillisecond)->Iterations(3);

// Baseline: least squares of the three magnitudes on [|Δx|, |Δy|, |Δθ|, bits, 1].
void BM_MemBaselineLinearFit2000(benchmark::State& state) {
  const auto& moves = training_moves();
  for (auto _ : state) {
    Eigen::MatrixXd a(static_cast<Eigen::Index>(moves.size()), 9);
    Eigen::MatrixXd b(static_cast<Eigen::Index>(moves.size()), 3);
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      const MoveSample& m = moves[static_cast<std::size_t>(i)];
      a.row(i) << std::abs(m.delta.x), std::abs(m.delta.y), std::abs(m.delta.theta), 0, 0, 0, 0, 0, 1;
      for (int c = 0; c < 5; ++c) a(i, 3 + c) = m.known.contains(kLocalizationColors[static_cast<std::size_t>(c)]);
      b.row(i) << m.error.x_mm, m.error.y_mm, m.error.theta_rad;
    }
    benchmark::DoNotOptimize(a.colPivHouseholderQr().solve(b).eval());
  }
}
BENCHMARK(BM_MemBaselineLinearFit2000)->Unit(benchmark::kMillisecond);

void BM_MemPredict(benchmark::State& state) {
  const MotionErrorModel& model = trained();
  double x = 0;
  for (auto _ : state) {
    x += 1;
    benchmark::DoNotOptimize(model.predict({x, 500, 0.3}, kKnownBeforeMoving));
  }
}
BENCHMARK(BM_MemPredict);

void BM_FeasibilityGeometricCheck648(benchmark::State& state) {
  const world::FieldStructure field = test::default_field();
  for (auto _ : state) benchmark::DoNotOptimize(FeasibilityModel::build(field, PoseGrid::over_play_area()));
}
BENCHMARK(BM_FeasibilityGeometricCheck648)->Unit(benchmark::kMillisecond);

void BM_PlanSearch648Cells(benchmark::State& state) {
  const world::FieldStructure field = test::default_field();
  const FeasibilityModel fm = FeasibilityModel::build(field, PoseGrid::over_play_area());
  const PathEvaluator evaluator(fm, trained(), {});
  SearchStats stats;
  for (auto _ : state) stats = search_plan(evaluator, {266, 334, world::deg_to_rad(-128)}).stats;
  state.counters["candidates"] = stats.candidate_paths;
  state.counters["steps_evaluated"] = static_cast<double>(stats.steps_evaluated);
  state.counters["paths_completed"] = static_cast<double>(stats.paths_completed);
}
BENCHMARK(BM_PlanSearch648Cells)->Unit(benchmark::kMillisecond);

// A replan after a failed step (yellow learned, pink failed at the first plan's pink cell): two colors left,
// beside BM_PlanSearch648Cells's three from the start.
void BM_ReplanSearch648CellsTwoColorsLeft(benchmark::State& state) {
  const world::FieldStructure field = test::default_field();
  const FeasibilityModel fm = FeasibilityModel::build(field, PoseGrid::over_play_area());
  const PathEvaluator evaluator(fm, trained(), {});
  const world::Pose2D believed{266, 334, world::deg_to_rad(-128)};
  const ColorSet yellow_known = kKnownBeforeMoving.with(FieldColor::Yellow);
  const std::optional<Plan> first = search_plan(evaluator, PlanStart(believed, yellow_known, {})).plan;
  if (!first) {
    state.SkipWithError("no plan from the replan's start");
    return;
  }
  const PlanStep& pink = first->steps.front().color == FieldColor::Pink ? first->steps.front() : first->steps.back();
  const PlanStart after_failure(believed, yellow_known, {{pink.target, FieldColor::Pink}});
  SearchStats stats;
  for (auto _ : state) stats = search_plan(evaluator, after_failure).stats;
  state.counters["candidates"] = stats.candidate_paths;
  state.counters["steps_evaluated"] = static_cast<double>(stats.steps_evaluated);
}
BENCHMARK(BM_ReplanSearch648CellsTwoColorsLeft)->Unit(benchmark::kMillisecond);

// The search with every route found afresh (a new evaluator, so an empty route cache), on the walled field.
void BM_PlanSearch648CellsWalledFreshRoutes(benchmark::State& state) {
  const FeasibilityModel fm = FeasibilityModel::build(test::walled_default_field(), PoseGrid::over_play_area());
  for (auto _ : state) {
    const PathEvaluator evaluator(fm, trained(), {});
    benchmark::DoNotOptimize(search_plan(evaluator, {-1200, -300, world::deg_to_rad(30)}));
  }
}
BENCHMARK(BM_PlanSearch648CellsWalledFreshRoutes)->Unit(benchmark::kMillisecond);

// One route around the wall, beside the straight check that is all a walk with nothing in its way costs.
void BM_RouteAroundTheWall(benchmark::State& state) {
  const world::Router router(test::walled_default_field());
  for (auto _ : state) benchmark::DoNotOptimize(router.waypoints({-1200, -300}, {2400, 1500}));
}
BENCHMARK(BM_RouteAroundTheWall)->Unit(benchmark::kMicrosecond);

void BM_RouteStraightCheck(benchmark::State& state) {
  const world::Router router(test::walled_default_field());
  for (auto _ : state) benchmark::DoNotOptimize(router.clear({-1200, -1300}, {2400, -1500}));
}
BENCHMARK(BM_RouteStraightCheck)->Unit(benchmark::kMicrosecond);

// Baseline: the exhaustive oracle, only affordable on a 3 × 4 × 4 grid.
void BM_PlanExhaustive48Cells(benchmark::State& state) {
  const world::FieldStructure field = test::default_field();
  const FeasibilityModel fm = FeasibilityModel::build(field, PoseGrid(3, 4, 4, 1800, 900));
  const PathEvaluator evaluator(fm, trained(), {});
  for (auto _ : state) benchmark::DoNotOptimize(exhaustive_search(evaluator, {266, 334, world::deg_to_rad(-128)}));
}
BENCHMARK(BM_PlanExhaustive48Cells)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace autocolor::planning
