#pragma once
// Where a learning session goes (Algorithm 2 lines 6-8): the global planner of core/planning when the trained
// motion error and feasibility models are at hand (`autocolor plan train`, kept in the store or in files), else
// a plan derived from the field's structure (each moving color from in front of an object that offers it, as
// the unknown-light experiment does).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/learning/learning_session.hpp"
#include "core/planning/feasibility_model.hpp"
#include "core/planning/motion_error_model.hpp"
#include "core/planning/path_evaluation.hpp"
#include "core/world/field.hpp"
#include "db/store.hpp"

namespace autocolor::daemon {

// The planner's trained models as read, with where they came from.
struct PlannerModels {
  planning::MotionErrorModel motion_error;
  planning::FeasibilityCounts feasibility;
  std::string origin;  // e.g. "store (scenario 'default')"
};

// Bad model bytes or a missing model file: the message names the file or the store's entry.
class PlannerModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The MEM and FM stored for `scenario_key` (put there by `autocolor plan train --db`); nothing when either is
// missing. Throws PlannerModelError when stored bytes do not read.
std::optional<PlannerModels> load_planner_models(const db::Store& store, const std::string& scenario_key);
// PREFIX.mem.yml and PREFIX.fm.yml as `autocolor plan train --out PREFIX` writes them. Throws PlannerModelError.
PlannerModels load_planner_model_files(const std::string& prefix);
// Keeps the MEM and FM under the scenario's name, where load_planner_models finds them (`saved_ms`: Unix time).
void store_planner_models(db::Store& store, const std::string& scenario_key, const planning::MotionErrorModel& mem,
                          const planning::FeasibilityCounts& counts, std::int64_t saved_ms);

struct LearningPlan {
  std::vector<learning::LearningStep> steps;
  std::string method;   // "global planner" or "structure-derived plan", with why
  double success_probability = -1;  // the planner's estimate; -1 when not planned by it
};

class LearningPlanner {
 public:
  // `models` may be empty (then every plan is structure-derived). Throws PlannerModelError when the models'
  // grid does not fit the field.
  LearningPlanner(const world::FieldStructure& field, std::optional<PlannerModels> models);
  ~LearningPlanner();

  // Not thread-safe: the path evaluation keeps the routes between positions it has walked.
  LearningPlan plan(const world::Pose2D& start) const;
  // After a failed step (learning::Replanner): the global planner's path for the colors still unknown; nothing
  // without models or when no path is likely enough to succeed (the session then goes on as planned).
  std::optional<LearningPlan> replan(const learning::ReplanRequest& request) const;
  bool has_models() const { return evaluator_ != nullptr; }
  const std::string& models_origin() const { return models_origin_; }

 private:
  std::optional<LearningPlan> search(const planning::PlanStart& start) const;

  struct Evaluator;
  world::FieldStructure field_;
  std::string models_origin_;
  std::unique_ptr<Evaluator> evaluator_;
};

}  // namespace autocolor::daemon
