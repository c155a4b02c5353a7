#include "io/color_map_file.hpp"

#include "core/color/color_map_serialization.hpp"
#include "io/file_bytes.hpp"
#include "io/input_error.hpp"

namespace autocolor::io {

color::ColorMap read_color_map_file(const std::filesystem::path& path) {
  try {
    return color::deserialize_color_map(read_file_bytes(path));
  } catch (const color::ColorMapFormatError& e) {
    throw InputError(path, e.what());
  }
}

void write_color_map_file(const std::filesystem::path& path, const color::ColorMap& map) {
  write_file_atomically(path, color::serialize_color_map(map));
}

}  // namespace autocolor::io
