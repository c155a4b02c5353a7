#pragma once
// The default scenario's field (robot/scenarios/default.json) built in code, so core tests need no files:
// beacons at (±1350, ±1950) outside the side lines, the yellow goal at +x, the blue goal at -x.

#include <numbers>
#include <utility>

#include "core/world/field.hpp"

namespace autocolor::planning::test {

inline world::FieldObject beacon(const char* id, double x, double y, world::FieldColor lower, world::FieldColor upper) {
  return {.id = id, .kind = world::ObjectKind::Beacon, .position = {x, y},
          .bands = {{lower, 200, 300}, {upper, 300, 400}}, .radius_mm = 50};
}

inline world::FieldObject goal(const char* id, double x, world::FieldColor color, double facing_rad) {
  return {.id = id, .kind = world::ObjectKind::Goal, .position = {x, 0}, .bands = {{color, 0, 300}},
          .width_mm = 800, .depth_mm = 300, .height_mm = 300, .facing_rad = facing_rad};
}

inline world::FieldStructure default_field() {
  using world::FieldColor;
  world::FieldStructure field;
  world::add_standard_lines(field);
  field.objects = {beacon("beacon-pink-yellow", 1350, 1950, FieldColor::Yellow, FieldColor::Pink),
                   beacon("beacon-yellow-pink", 1350, -1950, FieldColor::Pink, FieldColor::Yellow),
                   beacon("beacon-pink-blue", -1350, 1950, FieldColor::Blue, FieldColor::Pink),
                   beacon("beacon-blue-pink", -1350, -1950, FieldColor::Pink, FieldColor::Blue),
                   goal("goal-yellow", 2850, FieldColor::Yellow, world::deg_to_rad(180)),
                   goal("goal-blue", -2850, FieldColor::Blue, 0)};
  world::FieldObject ball{.id = "ball", .kind = world::ObjectKind::Ball, .position = {400, -300},
                          .bands = {{FieldColor::Orange, 0, 84}}, .radius_mm = 42, .is_landmark = false};
  field.objects.push_back(ball);
  return field;
}

// The default field with heldout-6's wall across its middle: two 300 × 800 mm goals back to back at y = 200,
// together spanning x 90..700, y -200..600.
inline world::FieldStructure walled_default_field() {
  world::FieldStructure field = default_field();
  for (auto [x, facing] : {std::pair{550.0, 0.0}, std::pair{240.0, std::numbers::pi}})
    field.objects.push_back({.id = "wall", .kind = world::ObjectKind::Goal, .position = {x, 200},
                             .bands = {{world::FieldColor::Yellow, 0, 300}}, .width_mm = 800, .depth_mm = 300,
                             .height_mm = 300, .facing_rad = facing});
  return field;
}

}  // namespace autocolor::planning::test
