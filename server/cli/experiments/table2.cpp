#include "server/cli/experiments/table2.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "server/cli/experiments/adaptation_json.hpp"
#include "server/cli/experiments/table2_experiment.hpp"

namespace autocolor::cli {
namespace {

using nlohmann::json;

struct Table2Arguments {
  std::string scenario;  // empty: the shipped default scenario
  std::vector<std::string> adapt;
  experiments::Table2Options options;
  double day_minutes = 10;  // the drift day's length; 0 skips it
  bool json_output = false;
};

void run_table2(const Table2Arguments& arguments) {
  experiments::Table2Options options = arguments.options;
  if (!arguments.adapt.empty()) {
    options.modes.clear();
    for (const std::string& value : arguments.adapt) options.modes.push_back(parse_adapt_mode("--adapt", value));
  }
  if (const std::string error = options.validation_error(); !error.empty())
    throw std::invalid_argument("table2: " + error);
  const scenario::Scenario scenario = load_experiment_scenario(arguments.scenario);
  const auto started = std::chrono::steady_clock::now();
  const experiments::Table2Result result = experiments::run_table2_experiment(scenario, options);
  std::optional<experiments::DriftDayResult> day;
  if (arguments.day_minutes > 0) {
    experiments::DriftDayOptions day_options;
    day_options.seed = options.seed;
    day_options.day_s = 60 * arguments.day_minutes;
    day = experiments::run_drift_day(scenario, day_options);
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  json day_json = nullptr;
  if (day)
    day_json = {{"day_s", 60 * arguments.day_minutes},  {"minor_updates", day->minor_updates},
                {"switches", day->switches},           {"new_illuminations", day->new_illuminations},
                {"stored_illuminations", day->stored_illuminations},
                {"segmentation", mean_sd_json(day->segmentation)}, {"detected_share", day->detected_share}};

  if (arguments.json_output) {
    json rows = json::array();
    for (const auto& row : result.rows)
      rows.push_back({{"adapt", agent::adapt_mode_name(row.mode)},
                      {"dist_err_mm", mean_sd_json(row.dist_err_mm)},
                      {"ang_err_deg", mean_sd_json(row.ang_err_deg)},
                      {"segmentation", mean_sd_json(row.segmentation)},
                      {"detected_share", mean_sd_json(row.detected_share)},
                      {"trials", row.trials},
                      {"undetected_trials", row.undetected_trials},
                      {"minor_updates", row.minor_updates},
                      {"major_detections", row.major_detections}});
    json trials = json::array();
    for (const auto& trial : result.trials)
      trials.push_back({{"adapt", agent::adapt_mode_name(trial.mode)}, {"illuminant", trial.illuminant},
                        {"object", trial.object}, {"trial", trial.trial}, {"frames", trial.frames},
                        {"detected_frames", trial.detected_frames}, {"dist_err_mm", trial.dist_err_mm},
                        {"ang_err_deg", trial.ang_err_deg}, {"segmentation", trial.segmentation},
                        {"minor_updates", trial.minor_updates}, {"major_detections", trial.major_detections}});
    const json document = {{"experiment", "table2"}, {"seed", options.seed}, {"trials", options.trials},
                           {"light", options.constant_light ? "constant" : "slow"},
                           {"scenario", scenario.name}, {"rows", rows}, {"frames", result.frames},
                           {"robot_seconds", result.robot_seconds}, {"wall_seconds", wall_s},
                           {"drift_day", day_json}, {"trial_results", trials}};
    std::cout << document.dump(2) << "\n";
    return;
  }
  std::printf("Table II on \"%s\": %d trials x %zu objects x %zu illuminants (seed %llu)\n", scenario.name.c_str(),
              options.trials, options.objects.size(), options.illuminants.size(),
              static_cast<unsigned long long>(options.seed));
  for (const auto& row : result.rows)
    std::printf("  adapt %-5s  dist %6.1f +- %5.1f mm  angle %5.2f +- %4.2f deg  segmentation %.3f  "
                "object seen in %.0f%% of frames  (%d trials, %d undetected, %d minor updates, %d major detections)\n",
                agent::adapt_mode_name(row.mode), row.dist_err_mm.mean, row.dist_err_mm.sd, row.ang_err_deg.mean,
                row.ang_err_deg.sd, row.segmentation.mean, 100 * row.detected_share.mean, row.trials,
                row.undetected_trials, row.minor_updates, row.major_detections);
  if (day)
    std::printf("  drift day of %.0f min: %d minor updates, %d switches, %d new illuminations, %zu stored, "
                "segmentation %.3f, object seen in %.0f%% of frames\n",
                arguments.day_minutes, day->minor_updates, day->switches, day->new_illuminations,
                day->stored_illuminations, day->segmentation.mean, 100 * day->detected_share);
  std::printf("  %zu frames, %.0f s robot time, %.1f s wall\n", result.frames, result.robot_seconds, wall_s);
}

}  // namespace

void add_table2_experiment(CLI::App& experiment) {
  auto arguments = std::make_shared<Table2Arguments>();
  CLI::App* command = experiment.add_subcommand(
      "table2", "Table II: slow light change at standstill, distance/angle error without and with Adapt_minor");
  command->add_option("--scenario", arguments->scenario, "Scenario file (default robot/scenarios/default.json)");
  command->add_option("--trials", arguments->options.trials, "Trials per object and illuminant")->capture_default_str();
  command->add_option("--seed", arguments->options.seed, "Seed of the whole run")->capture_default_str();
  command->add_option("--adapt", arguments->adapt, "Rows to run: none|minor|major|both (default: major both)");
  command->add_option("--day-minutes", arguments->day_minutes,
                      "Length of the drift day (robot minutes; 0 skips it)")->capture_default_str();
  command->add_flag("--constant-light", arguments->options.constant_light,
                    "Hold the start light over the interval (the ranging's own error, for reference)");
  command->add_flag("--json", arguments->json_output, "Print JSON");
  command->callback([arguments] { run_table2(*arguments); });
}

}  // namespace autocolor::cli
