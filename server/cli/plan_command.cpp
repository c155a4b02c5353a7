#include "server/cli/plan_command.hpp"

#include "server/cli/number_arguments.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/planning/baselines.hpp"
#include "db/store.hpp"
#include "server/daemon/learning_planner.hpp"
#include "core/planning/sequence_search.hpp"
#include "robot/scenario/scenario.hpp"
#include "robot/training/training_phase.hpp"

namespace autocolor::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

class PlanUsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

double milliseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The model files of a prefix: PREFIX.mem.yml (the MEM) and PREFIX.fm.yml (the FM's counts).
fs::path mem_path(const std::string& prefix) { return prefix + ".mem.yml"; }
fs::path fm_path(const std::string& prefix) { return prefix + ".fm.yml"; }

std::string read_file(const fs::path& path, const std::string& argument) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PlanUsageError(argument + ": cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_file(const fs::path& path, const std::string& bytes, const std::string& argument) {
  std::ofstream out(path, std::ios::binary);
  if (!out || !(out << bytes)) throw PlanUsageError(argument + ": cannot write " + path.string());
}

json error_json(const planning::PoseError& error) {
  return {{"x_mm", error.x_mm}, {"y_mm", error.y_mm}, {"theta_deg", world::rad_to_deg(error.theta_rad)}};
}

json plan_json(const planning::Plan& plan, const planning::PoseGrid& grid) {
  json steps = json::array();
  for (const planning::PlanStep& step : plan.steps)
    steps.push_back({{"color", color::name_of(step.color)},
                     {"cell", grid.describe(step.cell)},
                     {"target", {{"x_mm", step.target.x}, {"y_mm", step.target.y},
                                 {"theta_deg", world::rad_to_deg(step.target.theta)}}},
                     {"success_probability", step.success_probability},
                     {"expected_error", error_json(step.expected_error)}});
  return {{"steps", steps}, {"success_probability", plan.success_probability}, {"cost", plan.cost}};
}

// Opened before the training phase, so that a file that is not a store fails at once.
std::optional<db::Store> open_store(const std::string& path) {
  if (path.empty()) return std::nullopt;
  try {
    return std::optional<db::Store>(std::in_place, path);
  } catch (const db::StoreError& error) {
    throw PlanUsageError(std::string("--db: ") + error.what());
  }
}

struct TrainArguments {
  std::string scenario, out, db;
  std::size_t moves = 2000;
  std::uint64_t seed = 1;
  double held_out_share = 0.2;
  bool json_output = false;
};

void run_train(const TrainArguments& arguments) {
  const scenario::Scenario scene = scenario::load_scenario(arguments.scenario);
  std::optional<db::Store> store = open_store(arguments.db);
  const planning::PoseGrid grid = planning::PoseGrid::over_play_area(scene.field.play_length_mm, scene.field.play_width_mm);
  planner_training::TrainingPhaseOptions options;
  options.moves = arguments.moves;
  std::mt19937_64 rng(arguments.seed);

  const auto phase_start = Clock::now();
  planner_training::TrainingPhaseResult phase = planner_training::run_training_phase(scene, grid, options, rng);
  const double phase_ms = milliseconds_since(phase_start);

  const auto held_out_count = static_cast<std::size_t>(arguments.held_out_share * phase.moves.size());
  const std::vector<planning::MoveSample> held_out(phase.moves.end() - static_cast<std::ptrdiff_t>(held_out_count),
                                                   phase.moves.end());
  phase.moves.erase(phase.moves.end() - static_cast<std::ptrdiff_t>(held_out_count), phase.moves.end());
  const auto train_start = Clock::now();
  const planning::MotionErrorModel mem = planning::MotionErrorModel::train(phase.moves);
  const double train_ms = milliseconds_since(train_start);
  const planning::MemErrorSummary on_held_out = planning::evaluate(mem, held_out);

  if (!arguments.out.empty()) {
    write_file(mem_path(arguments.out), mem.write(), "--out");
    write_file(fm_path(arguments.out), phase.counts.write(), "--out");
  }
  if (store) {
    const auto now = std::chrono::system_clock::now().time_since_epoch();
    daemon::store_planner_models(*store, scene.name, mem, phase.counts,
                                 std::chrono::duration_cast<std::chrono::milliseconds>(now).count());
  }
  const json report = {
      {"scenario", scene.name},
      {"moves", arguments.moves},
      {"seed", arguments.seed},
      {"training_phase_ms", phase_ms},
      {"robot_seconds", phase.robot_seconds},
      {"mem_train_ms", train_ms},
      {"mem_train_samples", phase.moves.size()},
      {"held_out", {{"samples", on_held_out.samples},
                    {"mean_absolute_error", error_json(on_held_out.mean_absolute)},
                    {"rms_error", error_json(on_held_out.rms)},
                    {"mean_measured", error_json(on_held_out.mean_measured)}}},
      {"fm_attempts", phase.counts.total_attempts()},
      {"files", arguments.out.empty() ? json::array()
                                      : json::array({mem_path(arguments.out).string(), fm_path(arguments.out).string()})},
      {"store", arguments.db.empty() ? json(nullptr) : json{{"db", arguments.db}, {"scenario_key", scene.name}}}};
  if (arguments.json_output) {
    std::cout << report.dump(2) << "\n";
    return;
  }
  std::cout << "training phase: " << arguments.moves << " moves, " << phase.robot_seconds << " s robot time, "
            << phase_ms << " ms\n"
            << "MEM: trained on " << phase.moves.size() << " moves in " << train_ms << " ms; held-out ("
            << on_held_out.samples << ") mean |error - predicted|: " << on_held_out.mean_absolute.x_mm << " mm, "
            << on_held_out.mean_absolute.y_mm << " mm, " << world::rad_to_deg(on_held_out.mean_absolute.theta_rad)
            << " deg (mean measured " << on_held_out.mean_measured.x_mm << " mm, " << on_held_out.mean_measured.y_mm
            << " mm, " << world::rad_to_deg(on_held_out.mean_measured.theta_rad) << " deg)\n";
  if (!arguments.out.empty())
    std::cout << "wrote " << mem_path(arguments.out).string() << " and " << fm_path(arguments.out).string() << "\n";
  if (!arguments.db.empty())
    std::cout << "stored the MEM and FM in " << arguments.db << " for scenario '" << scene.name << "'\n";
}

struct ShowArguments {
  std::string scenario, model, start, db;
  double min_success = 0.5;
  std::uint64_t seed = 1;
  std::size_t moves = 400;  // of a quick training phase when no model is given
  bool json_output = false;
};

void run_show(const ShowArguments& arguments) {
  const scenario::Scenario scene = scenario::load_scenario(arguments.scenario);
  const world::Pose2D start = parse_pose_argument(arguments.start, "--start");
  const planning::PoseGrid grid = planning::PoseGrid::over_play_area(scene.field.play_length_mm, scene.field.play_width_mm);
  std::optional<planning::MotionErrorModel> mem;
  std::optional<planning::FeasibilityCounts> counts;
  if (!arguments.model.empty()) {
    mem = planning::MotionErrorModel::read(read_file(mem_path(arguments.model), "--model"));
    counts = planning::FeasibilityCounts::read(read_file(fm_path(arguments.model), "--model"));
  } else if (!arguments.db.empty()) {
    std::optional<daemon::PlannerModels> stored;
    try {
      stored = daemon::load_planner_models(db::Store(arguments.db, db::OpenMode::MustExist), scene.name);
    } catch (const std::runtime_error& error) {
      throw PlanUsageError(std::string("--db: ") + error.what());
    }
    if (!stored) throw PlanUsageError("--db: " + arguments.db + " holds no planner models for scenario '" + scene.name + "'");
    mem = std::move(stored->motion_error);
    counts = std::move(stored->feasibility);
  } else {
    planner_training::TrainingPhaseOptions options;
    options.moves = arguments.moves;
    std::mt19937_64 rng(arguments.seed);
    planner_training::TrainingPhaseResult phase = planner_training::run_training_phase(scene, grid, options, rng);
    mem = planning::MotionErrorModel::train(phase.moves);
    counts = std::move(phase.counts);
  }
  const planning::FeasibilityModel fm = planning::FeasibilityModel::build(scene.field, grid, {}, counts);
  const planning::PathEvaluator evaluator(fm, *mem, {.min_success_probability = arguments.min_success});
  const auto search_start = Clock::now();
  const planning::SearchResult result = planning::search_plan(evaluator, start);
  const double search_ms = milliseconds_since(search_start);
  const auto heuristic = planning::heuristic_plan(evaluator, scene.field, start);

  json report = {{"scenario", scene.name},
                 {"start", {{"x_mm", start.x}, {"y_mm", start.y}, {"theta_deg", world::rad_to_deg(start.theta)}}},
                 {"search_ms", search_ms},
                 {"candidates", result.stats.candidate_paths},
                 {"steps_evaluated", result.stats.steps_evaluated},
                 {"paths_completed", result.stats.paths_completed},
                 {"plan", result.plan ? plan_json(*result.plan, grid) : json(nullptr)},
                 {"heuristic", heuristic ? plan_json(*heuristic, grid) : json(nullptr)}};
  if (arguments.json_output) {
    std::cout << report.dump(2) << "\n";
    return;
  }
  std::cout << "search: " << search_ms << " ms, " << result.stats.paths_completed << " of "
            << result.stats.candidate_paths << " candidate paths evaluated fully\n";
  if (!result.plan) {
    std::cout << "no path reaches success probability " << arguments.min_success << "\n";
    return;
  }
  for (const planning::PlanStep& step : result.plan->steps)
    std::cout << "  learn " << color::name_of(step.color) << " at (" << step.target.x << ", " << step.target.y << ", "
              << world::rad_to_deg(step.target.theta) << " deg)  p = " << step.success_probability
              << "  expected error " << step.expected_error.x_mm << " mm, " << step.expected_error.y_mm << " mm, "
              << world::rad_to_deg(step.expected_error.theta_rad) << " deg\n";
  std::cout << "success probability " << result.plan->success_probability << ", cost " << result.plan->cost << "\n";
}

}  // namespace

void add_plan_command(CLI::App& app) {
  CLI::App* plan = app.add_subcommand("plan", "The planner of Algorithm 2: train its models, show a plan");
  plan->require_subcommand(1);

  auto train_arguments = std::make_shared<TrainArguments>();
  CLI::App* train = plan->add_subcommand("train", "Run the training phase on the simulated robot, train the MEM, count the FM");
  train->add_option("--scenario", train_arguments->scenario, "Scenario file")->required()->check(CLI::ExistingFile);
  train->add_option("--moves", train_arguments->moves, "Moves between random target poses")->check(CLI::Range(20, 100000));
  train->add_option("--seed", train_arguments->seed, "Seed of the training phase");
  train->add_option("--out", train_arguments->out, "Write PREFIX.mem.yml and PREFIX.fm.yml");
  train->add_option("--db", train_arguments->db, "Store the MEM and FM in this SQLite store (created if missing), "
                                                 "keyed by the scenario's name, where `autocolor serve` finds them");
  train->add_flag("--json", train_arguments->json_output, "Print the report as JSON");
  train->callback([train_arguments] { run_train(*train_arguments); });

  auto show_arguments = std::make_shared<ShowArguments>();
  CLI::App* show = plan->add_subcommand("show", "Print the motion sequence chosen from a start pose");
  show->add_option("--scenario", show_arguments->scenario, "Scenario file")->required()->check(CLI::ExistingFile);
  show->add_option("--start", show_arguments->start, "Start pose X,Y,THETA (mm, mm, degrees)")->required();
  show->add_option("--model", show_arguments->model, "PREFIX of `plan train --out` (else a quick training phase)");
  show->add_option("--db", show_arguments->db, "Store holding the models of `plan train --db` (instead of --model)")
      ->excludes("--model");
  show->add_option("--min-success", show_arguments->min_success, "Least success probability of a path")
      ->check(CLI::Range(0.0, 1.0));
  show->add_option("--seed", show_arguments->seed, "Seed of the quick training phase");
  show->add_flag("--json", show_arguments->json_output, "Print the plan as JSON");
  show->callback([show_arguments] { run_show(*show_arguments); });
}

}  // namespace autocolor::cli
