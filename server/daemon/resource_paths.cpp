#include "server/daemon/resource_paths.hpp"

#include <vector>

namespace autocolor::daemon {

std::optional<std::filesystem::path> find_in_tree(const std::filesystem::path& relative) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  std::vector<fs::path> roots;
  if (!error) {
    for (fs::path dir = executable.parent_path(); !dir.empty() && dir != dir.root_path(); dir = dir.parent_path()) {
      roots.push_back(dir);
    }
  }
  roots.emplace_back(AUTOCOLOR_SOURCE_DIR);
  for (const auto& root : roots) {
    if (fs::exists(root / relative, error)) return root / relative;
  }
  return std::nullopt;
}

}  // namespace autocolor::daemon
