#include "server/cli/experiments/unknown.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "server/cli/experiments/adaptation_json.hpp"
#include "server/cli/experiments/unknown_experiment.hpp"

namespace autocolor::cli {
namespace {

using nlohmann::json;

struct UnknownArguments {
  std::string scenario;  // empty: the shipped default scenario
  experiments::UnknownLightOptions options;
  bool json_output = false;
};

void run_unknown(const UnknownArguments& arguments) {
  const experiments::UnknownLightOptions& options = arguments.options;
  if (const std::string error = options.validation_error(); !error.empty())
    throw std::invalid_argument("unknown: " + error);
  const scenario::Scenario scenario = load_experiment_scenario(arguments.scenario);
  const auto started = std::chrono::steady_clock::now();
  const experiments::UnknownLightResult r = experiments::run_unknown_light_experiment(scenario, options);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  json events = json::array();
  for (const auto& event : r.events)
    if (event.kind != agent::AdaptationEventKind::kMinorUpdate)
      events.push_back({{"kind", agent::adaptation_event_name(event.kind)}, {"time_s", event.time_s},
                        {"from", event.from}, {"to", event.to}, {"message", event.message}});
  int minor_updates = 0;
  for (const auto& event : r.events) minor_updates += event.kind == agent::AdaptationEventKind::kMinorUpdate;
  const json document = {{"experiment", "unknown"},
                         {"seed", options.seed},
                         {"scenario", scenario.name},
                         {"known_light", {{"lux", options.known.lux}, {"cct_k", options.known.cct_k}}},
                         {"unknown_light", {{"lux", options.unknown.lux}, {"cct_k", options.unknown.cct_k}}},
                         {"detected", r.detected},
                         {"detect_s", r.detect_s},
                         {"learned", r.learned},
                         {"learn_s", r.learn_s},
                         {"learn_message", r.learn_message},
                         {"plan_method", r.plan_method},
                         {"segmentation", {{"learned_map", r.accuracy_learned},
                                           {"known_light_map", r.accuracy_known_map},
                                           {"labelled_baseline", r.accuracy_baseline}}},
                         {"recognised_known_again", r.recognised_known_again},
                         {"recognised_unknown_again", r.recognised_unknown_again},
                         {"learnings", r.learnings},
                         {"illuminations", r.illuminations},
                         {"minor_updates", minor_updates},
                         {"events", events},
                         {"wall_seconds", wall_s}};
  if (arguments.json_output) {
    std::cout << document.dump(2) << "\n";
    return;
  }
  std::printf("A light never met on \"%s\" (seed %llu)\n", scenario.name.c_str(),
              static_cast<unsigned long long>(options.seed));
  std::printf("  detected %s after %.2f s; learned %s in %.0f s robot time\n", r.detected ? "yes" : "NO", r.detect_s,
              r.learned ? "yes" : "NO", r.learn_s);
  std::printf("  plan: %s%s%s\n", r.plan_method.c_str(), r.learn_message.empty() ? "" : "; not learned: ",
              r.learn_message.c_str());
  std::printf("  segmentation under it: learned map %.3f, known light's map %.3f, labelled baseline %.3f\n",
              r.accuracy_learned, r.accuracy_known_map, r.accuracy_baseline);
  std::printf("  recognised the known light again: %s; the new one again: %s; %d learning(s), %zu illuminations\n",
              r.recognised_known_again ? "yes" : "NO", r.recognised_unknown_again ? "yes" : "NO", r.learnings,
              r.illuminations);
}

}  // namespace

void add_unknown_experiment(CLI::App& experiment) {
  auto arguments = std::make_shared<UnknownArguments>();
  CLI::App* command = experiment.add_subcommand(
      "unknown", "A light never met: time to detect it, to learn it, accuracy after, recognised again");
  command->add_option("--scenario", arguments->scenario, "Scenario file (default robot/scenarios/default.json)");
  command->add_option("--seed", arguments->options.seed, "Seed of the whole run")->capture_default_str();
  command->add_flag("--structure-plan", [arguments](std::int64_t) { arguments->options.global_planner = false; },
                    "Learn along a structure-derived plan instead of Algorithm 2's (no planner training)");
  command->add_flag("--json", arguments->json_output, "Print JSON");
  command->callback([arguments] { run_unknown(*arguments); });
}

}  // namespace autocolor::cli
