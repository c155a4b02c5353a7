#include "server/daemon/learning_planner.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/learning/planned_steps.hpp"
#include "core/learning/structure_plan.hpp"
#include "core/planning/path_evaluation.hpp"
#include "core/planning/pose_grid.hpp"
#include "core/planning/sequence_search.hpp"

namespace autocolor::daemon {

using color::FieldColor;

namespace {

std::string text_of(const std::vector<std::uint8_t>& bytes) { return {bytes.begin(), bytes.end()}; }

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PlannerModelError("planner models: cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

planning::PoseGrid grid_of(const world::FieldStructure& field) {
  return planning::PoseGrid::over_play_area(field.play_length_mm, field.play_width_mm);
}

}  // namespace

std::optional<PlannerModels> load_planner_models(const db::Store& store, const std::string& scenario_key) {
  const auto mem = store.planner_model(db::PlannerModelKind::MotionError, scenario_key);
  const auto fm = store.planner_model(db::PlannerModelKind::Feasibility, scenario_key);
  if (!mem || !fm) return std::nullopt;
  const std::string where = store.file().string() + " (scenario '" + scenario_key + "')";
  try {
    return PlannerModels{planning::MotionErrorModel::read(text_of(mem->data)),
                         planning::FeasibilityCounts::read(text_of(fm->data)), "store " + where};
  } catch (const std::exception& error) {  // the readers' own errors, or OpenCV's on garbled text
    throw PlannerModelError("planner models in " + where + ": " + error.what());
  }
}

PlannerModels load_planner_model_files(const std::string& prefix) {
  const std::string mem_path = prefix + ".mem.yml", fm_path = prefix + ".fm.yml";
  const std::string mem = read_whole_file(mem_path), fm = read_whole_file(fm_path);
  try {
    return PlannerModels{planning::MotionErrorModel::read(mem), planning::FeasibilityCounts::read(fm),
                         "files " + mem_path + ", " + fm_path};
  } catch (const std::exception& error) {  // the readers' own errors, or OpenCV's on garbled text
    throw PlannerModelError("planner models " + prefix + ".{mem,fm}.yml: " + error.what());
  }
}

void store_planner_models(db::Store& store, const std::string& scenario_key, const planning::MotionErrorModel& mem,
                          const planning::FeasibilityCounts& counts, std::int64_t saved_ms) {
  const auto bytes = [](const std::string& text) { return std::vector<std::uint8_t>(text.begin(), text.end()); };
  store.put_planner_model({db::PlannerModelKind::MotionError, scenario_key, planning::MotionErrorModel::kFormatVersion,
                           bytes(mem.write()), saved_ms});
  store.put_planner_model({db::PlannerModelKind::Feasibility, scenario_key, planning::FeasibilityCounts::kFormatVersion,
                           bytes(counts.write()), saved_ms});
}

struct LearningPlanner::Evaluator {
  Evaluator(const world::FieldStructure& field, PlannerModels models)
      : motion_error(std::move(models.motion_error)),
        feasibility(planning::FeasibilityModel::build(field, grid_of(field), {}, std::move(models.feasibility))),
        evaluator(feasibility, motion_error, {}) {}
  planning::MotionErrorModel motion_error;
  planning::FeasibilityModel feasibility;
  planning::PathEvaluator evaluator;
};

LearningPlanner::LearningPlanner(const world::FieldStructure& field, std::optional<PlannerModels> models)
    : field_(field) {
  if (!models) return;
  models_origin_ = models->origin;
  try {
    evaluator_ = std::make_unique<Evaluator>(field_, std::move(*models));
  } catch (const planning::FeasibilityModelError& error) {
    throw PlannerModelError("planner models from " + models_origin_ + " do not fit the field: " + error.what());
  }
}

LearningPlanner::~LearningPlanner() = default;

std::optional<LearningPlan> LearningPlanner::search(const planning::PlanStart& start) const {
  if (!evaluator_) return std::nullopt;
  const planning::SearchResult searched = planning::search_plan(evaluator_->evaluator, start);
  if (!searched.plan) return std::nullopt;
  LearningPlan plan;
  plan.steps = learning::learning_steps(*searched.plan);
  plan.success_probability = searched.plan->success_probability;
  char text[160];
  std::snprintf(text, sizeof text, "global planner (success probability %.2f, %zu paths evaluated fully)",
                searched.plan->success_probability, searched.stats.paths_completed);
  plan.method = text;
  return plan;
}

LearningPlan LearningPlanner::plan(const world::Pose2D& start) const {
  if (std::optional<LearningPlan> searched = search(start)) return std::move(*searched);
  LearningPlan plan;
  plan.method = evaluator_ ? "structure-derived plan (the global planner found no path likely enough to succeed)"
                           : "structure-derived plan (no trained planner models: run `autocolor plan train --db`)";
  plan.steps = learning::structure_plan(field_);
  return plan;
}

std::optional<LearningPlan> LearningPlanner::replan(const learning::ReplanRequest& request) const {
  return search(learning::plan_start(request));
}

}  // namespace autocolor::daemon
