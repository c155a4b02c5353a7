#include "robot/sim/materials.hpp"

namespace autocolor::sim {

Eigen::Vector3f field_color_reflectance(color::FieldColor color) {
  using color::FieldColor;
  switch (color) {
    case FieldColor::Green: return {0.035f, 0.15f, 0.05f};     // carpet
    case FieldColor::White: return {0.78f, 0.78f, 0.74f};     // lines, beacon poles
    case FieldColor::Orange: return {0.80f, 0.24f, 0.035f};   // ball
    case FieldColor::Pink: return {0.80f, 0.20f, 0.33f};      // beacon bands
    case FieldColor::Yellow: return {0.75f, 0.58f, 0.05f};    // goal, beacon bands
    case FieldColor::Blue: return {0.06f, 0.25f, 0.55f};      // sky-blue goal, beacon bands
    case FieldColor::Red: return {0.55f, 0.05f, 0.06f};       // a team's uniforms
    case FieldColor::DarkBlue: return {0.04f, 0.06f, 0.22f};  // the other team's uniforms
  }
  return {0.f, 0.f, 0.f};
}

std::vector<Material> field_color_materials() {
  std::vector<Material> materials;
  for (std::size_t i = 0; i < color::kFieldColorCount; ++i) {
    const auto color = static_cast<color::FieldColor>(i);
    materials.push_back({field_color_reflectance(color), color::label_of(color)});
  }
  return materials;
}

}  // namespace autocolor::sim
