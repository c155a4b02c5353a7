#include "server/cli/experiments/localize.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "core/vision/pipeline.hpp"
#include "io/color_map_file.hpp"
#include "robot/scenario/scenario.hpp"
#include "server/cli/experiments/localize_experiment.hpp"

namespace autocolor::cli {
namespace {

using nlohmann::json;

struct LocalizeArguments {
  std::string scenario, map;
  experiments::LocalizeExperimentOptions options;
  bool json_output = false;
};

json mean_sd_json(const experiments::MeanSd& value) { return {{"mean", value.mean}, {"sd", value.sd}}; }

void run_localize(const LocalizeArguments& arguments) {
  if (arguments.options.trials < 1)
    throw std::invalid_argument("--trials: expected at least 1, got " + std::to_string(arguments.options.trials));
  if (arguments.options.poses < 1)
    throw std::invalid_argument("--poses: expected at least 1, got " + std::to_string(arguments.options.poses));
  if (!(arguments.options.standstill_s >= 0))
    throw std::invalid_argument("--standstill: expected seconds >= 0");
  const scenario::Scenario scenario = scenario::load_scenario(arguments.scenario);
  const color::ColorMap map = io::read_color_map_file(arguments.map);
  if (!vision::labels_follow_field_colors(map))
    throw std::invalid_argument("--map: " + arguments.map +
                                ": its labels are not the field colors in order (green, white, pink, yellow, blue, orange)");

  const auto started = std::chrono::steady_clock::now();
  const experiments::LocalizeExperimentResult result =
      experiments::run_localize_experiment(scenario, map, arguments.options);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  if (arguments.json_output) {
    json samples = json::array();
    for (const experiments::PoseErrorSample& s : result.samples)
      samples.push_back({{"trial", s.trial},
                         {"pose", s.pose},
                         {"arrived", s.arrived},
                         {"truth", {s.truth.x, s.truth.y, world::rad_to_deg(s.truth.theta)}},
                         {"estimate", {s.estimate.x, s.estimate.y, world::rad_to_deg(s.estimate.theta)}}});
    const json document = {{"trials", arguments.options.trials},
                           {"poses", arguments.options.poses},
                           {"seed", arguments.options.seed},
                           {"scenario", scenario.name},
                           {"error", {{"x_cm", mean_sd_json(result.x_cm)},
                                      {"y_cm", mean_sd_json(result.y_cm)},
                                      {"theta_deg", mean_sd_json(result.theta_deg)}}},
                           {"timed_out_walks", result.timed_out},
                           {"frames", result.frames},
                           {"robot_seconds", result.robot_seconds},
                           {"wall_seconds", wall_s},
                           {"samples", samples}};
    std::cout << document.dump(2) << "\n";
    return;
  }
  std::printf("%d trials x %d poses on \"%s\" (seed %llu)\n", arguments.options.trials, arguments.options.poses,
              scenario.name.c_str(), static_cast<unsigned long long>(arguments.options.seed));
  std::printf("  x error     %5.1f +- %4.1f cm\n", result.x_cm.mean, result.x_cm.sd);
  std::printf("  y error     %5.1f +- %4.1f cm\n", result.y_cm.mean, result.y_cm.sd);
  std::printf("  theta error %5.1f +- %4.1f deg\n", result.theta_deg.mean, result.theta_deg.sd);
  std::printf("  %zu frames, %.0f s robot time, %.1f s wall, %d walks timed out\n", result.frames,
              result.robot_seconds, wall_s, result.timed_out);
}

}  // namespace

void add_localize_experiment(CLI::App& experiment) {
  auto arguments = std::make_shared<LocalizeArguments>();
  CLI::App* command = experiment.add_subcommand(
      "localize", "Localization error (x, y, theta vs the simulator's truth) at random poses, with a given map");
  command->add_option("--scenario", arguments->scenario, "Scenario file (JSON)")->required();
  command->add_option("--map", arguments->map, "Color map file (labels: the field colors)")->required();
  command->add_option("--trials", arguments->options.trials, "Trials, each from a known start pose")->capture_default_str();
  command->add_option("--poses", arguments->options.poses, "Random poses visited per trial")->capture_default_str();
  command->add_option("--seed", arguments->options.seed, "Seed of targets, simulator and filter")->capture_default_str();
  command->add_option("--standstill", arguments->options.standstill_s, "Seconds standing and scanning at each pose")
      ->capture_default_str();
  command->add_flag("--json", arguments->json_output, "Print JSON");
  command->callback([arguments] { run_localize(*arguments); });
}

}  // namespace autocolor::cli
