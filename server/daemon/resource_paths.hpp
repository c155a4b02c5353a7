#pragma once
// Finding the repository's shipped files (scenarios, the dashboard) from an installed or built binary.

#include <filesystem>
#include <optional>

namespace autocolor::daemon {

// `relative` (e.g. "robot/scenarios/default.json") under the first folder above the running executable that
// has it (build/bin and build/<preset>/bin lie inside the repository), else under the source tree this
// binary was built from.
std::optional<std::filesystem::path> find_in_tree(const std::filesystem::path& relative);

}  // namespace autocolor::daemon
