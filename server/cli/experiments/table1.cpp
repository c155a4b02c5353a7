#include "server/cli/experiments/table1.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/cli/experiments/table1_experiment.hpp"

namespace autocolor::cli {
namespace {

using nlohmann::json;

struct Table1Arguments {
  std::vector<std::string> scenarios;
  experiments::Table1Options options;
  bool json_output = false;
};

json mean_sd(const std::vector<double>& values) {
  const experiments::MeanSd summary = experiments::mean_sd(values);
  return {{"mean", summary.mean}, {"sd", summary.sd}};
}

json planner_json(const experiments::PlannerScore& score, int attempts) {
  json planner = {{"success_rate", attempts > 0 ? static_cast<double>(score.successes) / attempts : 0.0},
                  {"plans_found", score.plans},
                  {"successes", score.successes}};
  if (!score.search_ms.empty()) planner["search_ms"] = mean_sd(score.search_ms);
  return planner;
}

// Pools the per-configuration localization errors (each configuration's mean and sd are over its samples).
json localization_json(const std::vector<experiments::LocalizeExperimentResult>& results) {
  std::vector<double> x, y, theta;
  for (const auto& result : results)
    for (const auto& s : result.samples) {
      x.push_back(std::abs(s.estimate.x - s.truth.x) / 10);
      y.push_back(std::abs(s.estimate.y - s.truth.y) / 10);
      theta.push_back(std::abs(world::rad_to_deg(world::normalize_angle(s.estimate.theta - s.truth.theta))));
    }
  if (x.empty()) return nullptr;
  return {{"x_cm", mean_sd(x)}, {"y_cm", mean_sd(y)}, {"theta_deg", mean_sd(theta)}};
}

json runs_json(const std::vector<experiments::Table1Run>& runs) {
  json list = json::array();
  for (const experiments::Table1Run& run : runs) {
    json recall = json::object();
    for (const auto& [name, value] : run.recall) recall[name] = value;
    list.push_back({{"config", run.config}, {"start", run.start}, {"planner", run.planner}, {"success", run.success},
                    {"recall", recall}, {"learned", run.learned}, {"unlearned", run.unlearned}, {"replans", run.replans},
                    {"extended", run.extended},
                    {"camera", run.camera}});
  }
  return list;
}

void run_table1(const Table1Arguments& arguments) {
  std::vector<scenario::Scenario> scenarios;
  for (const std::string& path : arguments.scenarios) scenarios.push_back(scenario::load_scenario(path));
  const experiments::Table1Result result = experiments::run_table1_experiment(scenarios, arguments.options);
  const int attempts = static_cast<int>(result.configs.size()) * result.starts;
  std::vector<double> mem_ms = result.mem_train_ms;
  const json document = {
      {"configs", result.configs},
      {"starts", result.starts},
      {"seed", arguments.options.seed},
      {"planners", {{"global", planner_json(result.global, attempts)},
                    {"heuristic", planner_json(result.heuristic, attempts)},
                    {"random", planner_json(result.random, attempts)}}},
      {"localization", {{"learned", localization_json(result.localization_learned)},
                        {"labeled", localization_json(result.localization_labeled)}}},
      {"segmentation", {{"learned", mean_sd(result.segmentation_learned)},
                        {"labeled", mean_sd(result.segmentation_labeled)}}},
      {"robot_seconds_to_learn", mean_sd(result.robot_seconds_to_learn)},
      {"mem_train_ms", experiments::mean_sd(mem_ms).mean},
      {"runs", runs_json(result.runs)}};
  if (arguments.json_output) {
    std::cout << document.dump(2) << "\n";
    return;
  }
  std::printf("Table I over %zu configurations x %d starts (seed %llu)\n", result.configs.size(), result.starts,
              static_cast<unsigned long long>(arguments.options.seed));
  for (const char* name : {"global", "heuristic", "random"})
    std::printf("  plan %-9s success %5.1f%%\n", name,
                100 * document["planners"][name]["success_rate"].get<double>());
  std::printf("  search %.1f ms (mean), MEM training %.0f ms, robot time to learn %.0f s (mean)\n",
              experiments::mean_sd(result.global.search_ms).mean, document["mem_train_ms"].get<double>(),
              experiments::mean_sd(result.robot_seconds_to_learn).mean);
  std::printf("  segmentation learned %.1f%%, labelled %.1f%%\n", 100 * experiments::mean_sd(result.segmentation_learned).mean,
              100 * experiments::mean_sd(result.segmentation_labeled).mean);
  std::cout << "  localization " << document["localization"].dump() << "\n";
}

}  // namespace

void add_table1_experiment(CLI::App& experiment) {
  auto arguments = std::make_shared<Table1Arguments>();
  CLI::App* command = experiment.add_subcommand(
      "table1", "Planning success, localization and segmentation with learned vs labelled maps (paper Table I)");
  arguments->scenarios = {"robot/scenarios/challenge-1.json", "robot/scenarios/challenge-2.json",
                          "robot/scenarios/challenge-3.json", "robot/scenarios/challenge-4.json",
                          "robot/scenarios/challenge-5.json"};
  command->add_option("--scenario", arguments->scenarios, "Scenario files (JSON), one configuration each")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  command->add_option("--starts", arguments->options.starts, "Start poses per configuration")->capture_default_str();
  command->add_option("--seed", arguments->options.seed, "Seed of training, sessions and evaluation")->capture_default_str();
  command->add_option("--moves", arguments->options.training_moves, "Moves of the planner's training phase")
      ->capture_default_str();
  command->add_option("--trials", arguments->options.localization_trials,
                      "Localization trials per configuration (0: skip)")->capture_default_str();
  command->add_option("--poses", arguments->options.localization_poses, "Poses per localization trial")
      ->capture_default_str();
  const std::map<std::string, experiments::SessionTracker> trackers = {
      {"lines", experiments::SessionTracker::LinesAndLandmarks},
      {"landmarks", experiments::SessionTracker::Landmarks},
      {"dead-reckoning", experiments::SessionTracker::DeadReckoning}};
  command->add_option("--tracker", arguments->options.tracker,
                      "How learning sessions track the pose: lines (lines and landmarks of the known colors), "
                      "landmarks (landmarks only) or dead-reckoning")
      ->transform(CLI::CheckedTransformer(trackers, CLI::ignore_case))
      ->default_str("lines");
  command->add_flag("--uncorrected-camera{false}", arguments->options.correct_vignetting,
                    "Learn and score on the camera's raw frames (no vignetting calibration)");
  command->add_flag("--open-loop{false}", arguments->options.replan_failed_steps,
                    "Run each plan open loop, as the paper: no new plan after a failed step");
  command->add_option("--start", arguments->options.only_starts,
                      "Execute only this start's plans (repeatable); the plans and seeds stay the full run's, so "
                      "a run repeats exactly");
  command->add_option("--planner", arguments->options.only_planners,
                      "Execute only this planner's plans: global, heuristic or random (repeatable)")
      ->check(CLI::IsMember({"global", "heuristic", "random"}));
  command->add_flag("--json", arguments->json_output, "Print JSON");
  command->callback([arguments] { run_table1(*arguments); });
}

}  // namespace autocolor::cli
