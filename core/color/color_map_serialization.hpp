#pragma once
// The color map file format (docs/colormap-format.md): bytes in, bytes out; files are io/'s business.

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/color/color_map.hpp"

namespace autocolor::color {

inline constexpr std::uint32_t kColorMapFormatVersion = 1;

// Bytes that are not a valid color map: the message says what is wrong (bad magic, unsupported version,
// truncated, size mismatch, corrupt body, invalid contents).
class ColorMapFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::vector<std::uint8_t> serialize_color_map(const ColorMap& map);

// Throws ColorMapFormatError. serialize(deserialize(bytes)) == bytes for every accepted input written by this version.
ColorMap deserialize_color_map(const std::vector<std::uint8_t>& bytes);

}  // namespace autocolor::color
