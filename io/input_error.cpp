#include "io/input_error.hpp"

namespace autocolor::io {

InputError::InputError(const std::filesystem::path& path, const std::string& what)
    : std::runtime_error(path.string() + ": " + what) {}

}  // namespace autocolor::io
