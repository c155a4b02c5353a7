#pragma once
// A simulated world read from a scenario file (docs/scenario.md): the field's structure, what stands around it,
// where the robot may start, how the light changes, and the seed that makes a run repeatable.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/world/field.hpp"
#include "core/world/pose.hpp"
#include "robot/scenario/lighting_schedule.hpp"

namespace autocolor::scenario {

// Bad scenario input; the message names the file and the field, e.g. "objects[2].position: expected [x, y] in mm".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Something off the field that is no field color (furniture, people's legs, bags): an upright box.
struct ClutterBox {
  std::string id;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // mm, centre of the footprint
  double width_mm = 0, depth_mm = 0, height_mm = 0;
  double facing_rad = 0;
  Eigen::Vector3d reflectance = Eigen::Vector3d::Constant(0.3);  // linear RGB, 0..1
};

// The room around the carpet: a floor and four walls that fill the background.
struct Room {
  double length_mm = 9000, width_mm = 7000, wall_height_mm = 3000;
  Eigen::Vector3d wall_reflectance{0.50, 0.47, 0.40};
  Eigen::Vector3d floor_reflectance{0.22, 0.19, 0.15};
};

// Where the light comes from (for shading): a direction plus a diffuse share that reaches every surface.
struct LightGeometry {
  double azimuth_rad = 0.6;     // direction towards the light, counter-clockwise from +x
  double elevation_rad = 1.05;  // above the horizon
  double ambient_share = 0.45;  // share of a horizontal surface's light that is diffuse
};

struct Scenario {
  std::string name;
  std::string description;
  world::FieldStructure field;
  std::vector<ClutterBox> clutter;
  Room room;
  LightGeometry light;
  std::vector<world::Pose2D> start_poses;  // at least one
  LightingSchedule lighting = LightingSchedule::constant({});
  std::uint64_t seed = 0;
};

// Parses and validates; `source_name` prefixes every error message. Throws ScenarioError.
Scenario parse_scenario(std::string_view json_text, const std::string& source_name);
Scenario load_scenario(const std::filesystem::path& path);

}  // namespace autocolor::scenario
