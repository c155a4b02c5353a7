#pragma once
// What the surfaces of the simulated world are made of: a linear-RGB reflectance and the ground-truth label.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/color/label.hpp"

namespace autocolor::sim {

struct Material {
  Eigen::Vector3f reflectance = Eigen::Vector3f::Zero();  // linear RGB, 0..1
  color::Label label = color::kUnknownLabel;               // what a labeller would call it
};

// Reflectances of the field's paints and plastics. Chosen so neighbouring colors share hue ranges the way real
// ones do: pink, orange and red differ mostly in green and blue; yellow and orange in green; blue and dark blue
// in brightness; white under tungsten moves towards yellow.
Eigen::Vector3f field_color_reflectance(color::FieldColor color);

// Material indices: the eight field colors first (index = FieldColor value), then the room's floor and walls,
// then one per clutter box.
inline constexpr std::uint8_t kFloorMaterial = 8, kWallMaterial = 9, kFirstClutterMaterial = 10;

std::vector<Material> field_color_materials();

}  // namespace autocolor::sim
