#pragma once
// JSON and argument helpers the adaptation experiments' commands share.
#include <string>

#include <nlohmann/json.hpp>

#include "core/agent/illumination_adapter.hpp"
#include "robot/scenario/scenario.hpp"
#include "server/cli/experiments/localize_experiment.hpp"

namespace autocolor::cli {

inline nlohmann::json mean_sd_json(const experiments::MeanSd& value) {
  return {{"mean", value.mean}, {"sd", value.sd}};
}

// Parses `--adapt` values; throws std::invalid_argument naming the option.
agent::AdaptMode parse_adapt_mode(const std::string& option, const std::string& value);

// `path`, or the shipped robot/scenarios/default.json when it is empty.
scenario::Scenario load_experiment_scenario(const std::string& path);

}  // namespace autocolor::cli
