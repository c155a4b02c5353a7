#pragma once
// Bad input from a file or folder: the message names the path and what is wrong with it.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace autocolor::io {

class InputError : public std::runtime_error {
 public:
  InputError(const std::filesystem::path& path, const std::string& what);
};

}  // namespace autocolor::io
