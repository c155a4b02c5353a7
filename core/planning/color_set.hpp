#pragma once
// Sets of field colors as bit masks: the colors the robot already knows, in the order the planner uses them.

#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>

#include "core/color/label.hpp"

namespace autocolor::planning {

using color::FieldColor;

// The colors localization needs (paper §VI-A): the MEM has one input bit for each, in this order.
inline constexpr std::array<FieldColor, 5> kLocalizationColors = {FieldColor::Pink, FieldColor::Yellow,
                                                                  FieldColor::Blue, FieldColor::Green,
                                                                  FieldColor::White};
// Learned by moving to a planned pose, one a pose: the search orders these.
inline constexpr std::array<FieldColor, 3> kPlannedColors = {FieldColor::Pink, FieldColor::Yellow, FieldColor::Blue};
// Learned by scanning in place at the start pose, before any move.
inline constexpr std::array<FieldColor, 2> kScannedColors = {FieldColor::Green, FieldColor::White};

class ColorSet {
 public:
  constexpr ColorSet() = default;
  constexpr ColorSet(std::initializer_list<FieldColor> colors) {
    for (FieldColor color : colors) bits_ |= bit(color);
  }
  static constexpr ColorSet from_bits(std::uint8_t bits) {
    ColorSet set;
    set.bits_ = bits;
    return set;
  }

  constexpr bool contains(FieldColor color) const { return (bits_ & bit(color)) != 0; }
  constexpr ColorSet with(FieldColor color) const { return from_bits(static_cast<std::uint8_t>(bits_ | bit(color))); }
  constexpr std::uint8_t bits() const { return bits_; }
  constexpr bool empty() const { return bits_ == 0; }
  friend constexpr bool operator==(ColorSet, ColorSet) = default;

  std::string to_string() const;  // e.g. "{green, white, yellow}"

 private:
  static constexpr std::uint8_t bit(FieldColor color) {
    return static_cast<std::uint8_t>(1u << color::label_of(color));
  }
  std::uint8_t bits_ = 0;
};

// What the robot knows when the planned moves begin: the scanned colors.
inline constexpr ColorSet kKnownBeforeMoving = {FieldColor::Green, FieldColor::White};

// Index 0..7 of the subset of kPlannedColors within `known` (bit i = kPlannedColors[i]); the feasibility model
// keeps one table per such subset.
constexpr int planned_subset_index(ColorSet known) {
  int index = 0;
  for (std::size_t i = 0; i < kPlannedColors.size(); ++i)
    if (known.contains(kPlannedColors[i])) index |= 1 << i;
  return index;
}
inline constexpr int kPlannedSubsetCount = 1 << kPlannedColors.size();

// kKnownBeforeMoving plus the planned colors of subset `index`.
constexpr ColorSet known_from_planned_subset(int index) {
  ColorSet known = kKnownBeforeMoving;
  for (std::size_t i = 0; i < kPlannedColors.size(); ++i)
    if (index & (1 << i)) known = known.with(kPlannedColors[i]);
  return known;
}

// Index of `color` in kPlannedColors, or -1.
constexpr int planned_index(FieldColor color) {
  for (std::size_t i = 0; i < kPlannedColors.size(); ++i)
    if (kPlannedColors[i] == color) return static_cast<int>(i);
  return -1;
}

}  // namespace autocolor::planning
