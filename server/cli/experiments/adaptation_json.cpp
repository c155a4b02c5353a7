#include "server/cli/experiments/adaptation_json.hpp"

#include <stdexcept>

#include "server/daemon/resource_paths.hpp"

namespace autocolor::cli {

agent::AdaptMode parse_adapt_mode(const std::string& option, const std::string& value) {
  if (const auto mode = agent::adapt_mode_from_name(value)) return *mode;
  throw std::invalid_argument(option + ": expected none, minor, major or both, got '" + value + "'");
}

scenario::Scenario load_experiment_scenario(const std::string& path) {
  if (!path.empty()) return scenario::load_scenario(path);
  const auto shipped = daemon::find_in_tree("robot/scenarios/default.json");
  if (!shipped) throw std::invalid_argument("--scenario: robot/scenarios/default.json not found; give a scenario file");
  return scenario::load_scenario(*shipped);
}

}  // namespace autocolor::cli
