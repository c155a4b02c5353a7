#include "server/cli/experiments/table3.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "server/cli/experiments/adaptation_json.hpp"
#include "server/cli/experiments/table3_experiment.hpp"

namespace autocolor::cli {
namespace {

using nlohmann::json;

struct Table3Arguments {
  std::string scenario;  // empty: the shipped default scenario
  experiments::Table3Options options;
  std::vector<std::string> conditions;  // CHANGE:ADAPT; empty: the paper's six rows
  bool json_output = false;
};

// "slow:both" -> one of the paper's rows; a condition the table does not have is an error naming it.
experiments::Table3Condition parse_condition(const std::string& text) {
  for (const experiments::Table3Condition& condition : experiments::paper_table3_conditions())
    if (text == std::string(experiments::light_change_name(condition.change)) + ":" +
                    agent::adapt_mode_name(condition.adapt))
      return condition;
  throw std::invalid_argument("table3: --condition '" + text +
                              "' is not one of constant:none, slow:major, slow:both, sudden:minor, sudden:both, "
                              "sudden+slow:both");
}

void run_table3_rows(const Table3Arguments& arguments) {
  const experiments::Table3Options& options = arguments.options;
  if (const std::string error = options.validation_error(); !error.empty())
    throw std::invalid_argument("table3: " + error);
  const scenario::Scenario scenario = load_experiment_scenario(arguments.scenario);
  const auto started = std::chrono::steady_clock::now();
  const experiments::Table3Result result = experiments::run_table3_experiment(scenario, options);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  if (arguments.json_output) {
    json rows = json::array();
    for (const auto& row : result.rows)
      rows.push_back({{"illum", experiments::light_change_name(row.condition.change)},
                      {"adapt", agent::adapt_mode_name(row.condition.adapt)},
                      {"time_s", mean_sd_json(row.time_s)},
                      {"fails", row.fails},
                      {"trials", row.trials},
                      {"minor_updates", row.minor_updates},
                      {"switches", row.switches},
                      {"new_illuminations", row.new_illuminations}});
    json trials = json::array();
    for (const auto& trial : result.trials)
      trials.push_back({{"illum", experiments::light_change_name(trial.condition.change)},
                        {"adapt", agent::adapt_mode_name(trial.condition.adapt)},
                        {"illuminant", trial.illuminant}, {"trial", trial.trial}, {"reached", trial.reached},
                        {"time_s", trial.time_s}, {"minor_updates", trial.minor_updates},
                        {"switches", trial.switches}, {"new_illuminations", trial.new_illuminations}});
    const json document = {{"experiment", "table3"}, {"seed", options.seed}, {"trials", options.trials},
                           {"time_limit_s", options.time_limit_s}, {"scenario", scenario.name},
                           {"rows", rows}, {"robot_seconds", result.robot_seconds}, {"wall_seconds", wall_s},
                           {"trial_results", trials}};
    std::cout << document.dump(2) << "\n";
    return;
  }
  std::printf("Table III on \"%s\": %d trials x %zu illuminants, limit %.0f s (seed %llu)\n", scenario.name.c_str(),
              options.trials, options.illuminants.size(), options.time_limit_s,
              static_cast<unsigned long long>(options.seed));
  for (const auto& row : result.rows)
    std::printf("  %-12s + %-5s  %6.2f +- %5.2f s  %2d fails of %d  (%d minor updates, %d switches, %d new)\n",
                experiments::light_change_name(row.condition.change), agent::adapt_mode_name(row.condition.adapt),
                row.time_s.mean, row.time_s.sd, row.fails, row.trials, row.minor_updates, row.switches,
                row.new_illuminations);
  std::printf("  %.0f s robot time, %.1f s wall\n", result.robot_seconds, wall_s);
}

void run_table3(Table3Arguments arguments) {
  if (!arguments.conditions.empty()) {
    arguments.options.conditions.clear();
    for (const std::string& text : arguments.conditions) arguments.options.conditions.push_back(parse_condition(text));
  }
  run_table3_rows(arguments);
}

}  // namespace

void add_table3_experiment(CLI::App& experiment) {
  auto arguments = std::make_shared<Table3Arguments>();
  CLI::App* command = experiment.add_subcommand(
      "table3", "Table III: find-and-walk-to-object under constant, slow, sudden light with each adaptation");
  command->add_option("--scenario", arguments->scenario, "Scenario file (default robot/scenarios/default.json)");
  command->add_option("--trials", arguments->options.trials, "Trials per condition and illuminant")
      ->capture_default_str();
  command->add_option("--seed", arguments->options.seed, "Seed of the whole run")->capture_default_str();
  command->add_option("--time-limit", arguments->options.time_limit_s, "Seconds of robot time before a fail")
      ->capture_default_str();
  command->add_option("--slow-start", arguments->options.slow_start_s, "Seconds before a slow change alone begins")
      ->capture_default_str();
  command->add_option("--slow-duration", arguments->options.slow_s, "Seconds a slow change alone takes")
      ->capture_default_str();
  command->add_option("--condition", arguments->conditions,
                      "Only these rows (repeatable), e.g. slow:both; the trials' seeds stay those of the full table");
  command->add_flag("--json", arguments->json_output, "Print JSON");
  command->callback([arguments] { run_table3(*arguments); });
}

}  // namespace autocolor::cli
