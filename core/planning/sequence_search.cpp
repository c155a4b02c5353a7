#include "core/planning/sequence_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace autocolor::planning {

namespace {

constexpr int kDepth = static_cast<int>(kPlannedColors.size());
using Order = std::vector<FieldColor>;
using Cells = std::vector<int>;

// The orders of `colors` (given in kPlannedColors' order) in lexicographic order of their indices.
std::vector<Order> color_orders(Order colors) {
  std::vector<Order> orders;
  do {
    orders.push_back(colors);
  } while (std::next_permutation(colors.begin(), colors.end(), [](FieldColor a, FieldColor b) {
    return planned_index(a) < planned_index(b);
  }));
  return orders;
}

std::vector<Order> all_color_orders() { return color_orders(Order(kPlannedColors.begin(), kPlannedColors.end())); }

double candidate_count(int cells, int depth) {
  double count = 1;
  for (int i = 1; i <= depth; ++i) count *= cells * i;
  return count;
}

// The best complete path so far, compared by (cost, order, cells).
struct Best {
  bool found = false;
  double cost = INFINITY;
  int order = 0;
  Cells cells;
  double probability = 0;

  bool beaten_by(double candidate_cost, int candidate_order, const Cells& candidate_cells) const {
    if (!found) return true;
    return std::tie(candidate_cost, candidate_order, candidate_cells) < std::tie(cost, order, cells);
  }
};

Plan plan_of(const PathEvaluator& evaluator, const PlanStart& start, const Order& order, const Cells& cells) {
  std::vector<std::pair<world::Pose2D, FieldColor>> steps;
  for (std::size_t i = 0; i < order.size(); ++i)
    steps.emplace_back(evaluator.feasibility().grid().centre(cells[i]), order[i]);
  return evaluator.evaluate(start, steps);
}

class BranchAndBound {
 public:
  BranchAndBound(const PathEvaluator& evaluator, SearchStats& stats) : evaluator_(evaluator), stats_(stats) {}

  void run(const PlanStart& start, const std::vector<Order>& orders) {
    start_ = &start;
    for (int o = 0; o < static_cast<int>(orders.size()); ++o) {
      order_index_ = o;
      order_ = orders[static_cast<std::size_t>(o)];
      cells_.assign(order_.size(), -1);
      expand(evaluator_.start(start), 0);
    }
  }
  const Best& best() const { return best_; }

 private:
  struct Child {
    double cost;
    int cell;
    PathState state;
  };

  void expand(const PathState& state, int depth) {
    const FieldColor color = order_[static_cast<std::size_t>(depth)];
    const double threshold = evaluator_.options().min_success_probability;
    const FeasibilityModel& feasibility = evaluator_.feasibility();
    const PoseGrid& grid = feasibility.grid();
    std::vector<Child> children;
    for (int cell : feasibility.feasible_cells(color, state.known)) {
      if (!start_->allows(cell, color, grid)) continue;
      // The step's probability never exceeds the FM's value at the target cell.
      if (state.probability * feasibility.probability(cell, color, state.known) < threshold) continue;
      ++stats_.steps_evaluated;
      PathState next = evaluator_.step(state, grid.centre(cell), color);
      if (next.probability < threshold || next.probability == 0) continue;
      const double cost = evaluator_.cost(next.error);
      if (cost > best_.cost) continue;
      children.push_back({cost, cell, next});
    }
    std::stable_sort(children.begin(), children.end(), [](const Child& a, const Child& b) { return a.cost < b.cost; });
    for (const Child& child : children) {
      if (child.cost > best_.cost) break;  // sorted: the rest cost more too
      cells_[static_cast<std::size_t>(depth)] = child.cell;
      if (depth + 1 == static_cast<int>(order_.size())) {
        ++stats_.paths_completed;
        if (best_.beaten_by(child.cost, order_index_, cells_))
          best_ = {true, child.cost, order_index_, cells_, child.state.probability};
      } else {
        expand(child.state, depth + 1);
      }
    }
  }

  const PathEvaluator& evaluator_;
  SearchStats& stats_;
  const PlanStart* start_ = nullptr;
  Best best_;
  int order_index_ = 0;
  Order order_;
  Cells cells_;
};

SearchResult result_of(const PathEvaluator& evaluator, const PlanStart& start, const std::vector<Order>& orders,
                       const Best& best, const SearchStats& stats) {
  SearchResult result;
  result.stats = stats;
  if (best.found) result.plan = plan_of(evaluator, start, orders[static_cast<std::size_t>(best.order)], best.cells);
  return result;
}

}  // namespace

SearchResult search_plan(const PathEvaluator& evaluator, const PlanStart& start) {
  const Order unknown = start.unknown_planned();
  if (unknown.empty()) throw std::invalid_argument("search_plan: every planned color is known already");
  const std::vector<Order> orders = color_orders(unknown);
  SearchStats stats;
  stats.candidate_paths = candidate_count(evaluator.feasibility().grid().size(), static_cast<int>(unknown.size()));
  BranchAndBound search(evaluator, stats);
  search.run(start, orders);
  return result_of(evaluator, start, orders, search.best(), stats);
}

SearchResult search_plan(const PathEvaluator& evaluator, const world::Pose2D& start) {
  return search_plan(evaluator, PlanStart(start));
}

SearchResult exhaustive_search(const PathEvaluator& evaluator, const world::Pose2D& start) {
  static_assert(kDepth == 3, "the exhaustive oracle spells out three nested steps");
  const std::vector<Order> orders = all_color_orders();
  const int cells = evaluator.feasibility().grid().size();
  const PoseGrid& grid = evaluator.feasibility().grid();
  const double threshold = evaluator.options().min_success_probability;
  SearchStats stats;
  stats.candidate_paths = candidate_count(cells, kDepth);
  Best best;
  for (int o = 0; o < static_cast<int>(orders.size()); ++o) {
    const Order& order = orders[static_cast<std::size_t>(o)];
    const PathState s0 = evaluator.start(start);
    for (int c0 = 0; c0 < cells; ++c0) {
      const PathState s1 = evaluator.step(s0, grid.centre(c0), order[0]);
      ++stats.steps_evaluated;
      for (int c1 = 0; c1 < cells; ++c1) {
        const PathState s2 = evaluator.step(s1, grid.centre(c1), order[1]);
        ++stats.steps_evaluated;
        for (int c2 = 0; c2 < cells; ++c2) {
          const PathState s3 = evaluator.step(s2, grid.centre(c2), order[2]);
          stats.steps_evaluated += 1;
          ++stats.paths_completed;
          if (s3.probability < threshold || s3.probability == 0) continue;
          const double cost = evaluator.cost(s3.error);
          if (best.beaten_by(cost, o, {c0, c1, c2})) best = {true, cost, o, {c0, c1, c2}, s3.probability};
        }
      }
    }
  }
  return result_of(evaluator, start, orders, best, stats);
}

}  // namespace autocolor::planning
