#pragma once
// The color labels the robot learns (paper eq. 1: l in [0, N-1]) and the "unknown" marker.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace autocolor::color {

using Label = std::uint8_t;

// Label value for "no color model is likely enough" in maps and "unlabelled" in ground truth.
inline constexpr Label kUnknownLabel = 255;

// The colors of a RoboCup legged-league field, in the order the robot's maps use.
enum class FieldColor : Label { Green = 0, White, Orange, Pink, Yellow, Blue, Red, DarkBlue };
inline constexpr std::size_t kFieldColorCount = 8;

inline constexpr std::array<std::string_view, kFieldColorCount> kFieldColorNames = {
    "green", "white", "orange", "pink", "yellow", "blue", "red", "darkblue"};

constexpr Label label_of(FieldColor color) { return static_cast<Label>(color); }
constexpr std::string_view name_of(FieldColor color) { return kFieldColorNames[label_of(color)]; }

constexpr std::optional<FieldColor> field_color_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kFieldColorCount; ++i) {
    if (kFieldColorNames[i] == name) return static_cast<FieldColor>(i);
  }
  return std::nullopt;
}

}  // namespace autocolor::color
