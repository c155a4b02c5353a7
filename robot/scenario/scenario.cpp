#include "robot/scenario/scenario.hpp"

#include <algorithm>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/world/obstacles.hpp"

namespace autocolor::scenario {
namespace {

// The simulated body's collision disc (sim::LeggedMotionOptions::body_radius_mm): a start pose nearer an object
// than this puts the robot inside it.
constexpr double kBodyRadiusMm = 110;

using nlohmann::json;
using world::deg_to_rad;

// A JSON value together with its path in the document, so every error can say where it is.
struct Node {
  const json& value;
  std::string path;
  const std::string& source;

  [[noreturn]] void fail(const std::string& what) const {
    throw ScenarioError(source + ": " + (path.empty() ? std::string("(top level)") : path) + ": " + what);
  }

  Node child(const std::string& key) const { return {value.at(key), path.empty() ? key : path + "." + key, source}; }
  Node element(std::size_t i) const { return {value.at(i), path + "[" + std::to_string(i) + "]", source}; }

  bool has(const std::string& key) const { return value.contains(key); }

  // An object whose keys all come from `allowed` and that holds every key of `required`.
  const Node& expect_object(std::initializer_list<const char*> required, std::initializer_list<const char*> optional) const {
    if (!value.is_object()) fail("expected an object");
    for (const char* key : required)
      if (!value.contains(key)) fail(std::string("missing \"") + key + "\"");
    for (const auto& [key, unused] : value.items()) {
      const auto known = [&key](std::initializer_list<const char*> keys) {
        return std::any_of(keys.begin(), keys.end(), [&key](const char* k) { return key == k; });
      };
      if (!known(required) && !known(optional)) fail("unknown key \"" + key + "\"");
    }
    return *this;
  }

  std::size_t array_size() const {
    if (!value.is_array()) fail("expected an array");
    return value.size();
  }

  double number(const std::string& what = "a number") const {
    if (!value.is_number()) fail("expected " + what);
    return value.get<double>();
  }
  double positive(const std::string& what) const {
    const double v = number(what);
    if (!(v > 0)) fail("expected " + what + " > 0");
    return v;
  }
  std::string string() const {
    if (!value.is_string()) fail("expected a string");
    return value.get<std::string>();
  }
  // [x, y] in mm.
  Eigen::Vector2d point() const {
    if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number())
      fail("expected [x, y] in mm");
    return {value[0].get<double>(), value[1].get<double>()};
  }
  // [r, g, b] linear reflectances in 0..1.
  Eigen::Vector3d reflectance() const {
    if (!value.is_array() || value.size() != 3) fail("expected [r, g, b] reflectances in 0..1");
    Eigen::Vector3d rgb;
    for (int c = 0; c < 3; ++c) {
      if (!value[c].is_number() || value[c].get<double>() < 0 || value[c].get<double>() > 1)
        fail("expected [r, g, b] reflectances in 0..1");
      rgb[c] = value[c].get<double>();
    }
    return rgb;
  }
  color::FieldColor field_color() const {
    const std::string name = string();
    const auto found = color::field_color_from_name(name);
    if (!found) {
      std::string names;
      for (std::string_view n : color::kFieldColorNames) names += (names.empty() ? "" : ", ") + std::string(n);
      fail("unknown color \"" + name + "\" (expected one of " + names + ")");
    }
    return *found;
  }
};

world::ObjectKind parse_kind(const Node& node) {
  const std::string kind = node.string();
  if (kind == "beacon") return world::ObjectKind::Beacon;
  if (kind == "goal") return world::ObjectKind::Goal;
  if (kind == "ball") return world::ObjectKind::Ball;
  if (kind == "robot") return world::ObjectKind::Robot;
  node.fail("unknown kind \"" + kind + "\" (expected beacon, goal, ball or robot)");
}

std::vector<world::ColorBand> parse_bands(const Node& node) {
  std::vector<world::ColorBand> bands;
  for (std::size_t i = 0; i < node.array_size(); ++i) {
    const Node band = node.element(i);
    band.expect_object({"color", "bottom_mm", "top_mm"}, {});
    world::ColorBand parsed{band.child("color").field_color(), band.child("bottom_mm").number("a height in mm"),
                            band.child("top_mm").number("a height in mm")};
    if (parsed.bottom_mm < 0 || !(parsed.top_mm > parsed.bottom_mm))
      band.fail("expected 0 <= bottom_mm < top_mm");
    if (!bands.empty() && parsed.bottom_mm < bands.back().top_mm)
      band.fail("bands must go bottom to top without overlapping");
    bands.push_back(parsed);
  }
  if (bands.empty()) node.fail("expected at least one band");
  return bands;
}

world::FieldObject parse_object(const Node& node) {
  node.expect_object({"id", "kind", "position"},
                     {"bands", "color", "radius_mm", "width_mm", "depth_mm", "height_mm", "facing_deg", "landmark"});
  world::FieldObject object;
  object.id = node.child("id").string();
  object.kind = parse_kind(node.child("kind"));
  object.position = node.child("position").point();
  object.is_landmark = object.kind == world::ObjectKind::Beacon || object.kind == world::ObjectKind::Goal;
  if (node.has("landmark")) {
    if (!node.child("landmark").value.is_boolean()) node.child("landmark").fail("expected true or false");
    object.is_landmark = node.child("landmark").value.get<bool>();
  }
  if (node.has("facing_deg")) object.facing_rad = deg_to_rad(node.child("facing_deg").number("an angle in degrees"));

  const auto require = [&node](const char* key) {
    if (!node.has(key)) node.fail(std::string("missing \"") + key + "\" for this kind");
    return node.child(key);
  };
  const auto single_color = [&](double height_mm) {
    return std::vector<world::ColorBand>{{require("color").field_color(), 0.0, height_mm}};
  };
  switch (object.kind) {
    case world::ObjectKind::Beacon:
      object.radius_mm = require("radius_mm").positive("a radius in mm");
      object.bands = parse_bands(require("bands"));
      object.height_mm = object.bands.back().top_mm;
      break;
    case world::ObjectKind::Ball:
      object.radius_mm = require("radius_mm").positive("a radius in mm");
      object.height_mm = 2 * object.radius_mm;
      object.bands = single_color(object.height_mm);
      break;
    case world::ObjectKind::Goal:
    case world::ObjectKind::Robot:
      object.width_mm = require("width_mm").positive("a width in mm");
      object.depth_mm = require("depth_mm").positive("a depth in mm");
      object.height_mm = require("height_mm").positive("a height in mm");
      object.bands = single_color(object.height_mm);
      break;
  }
  return object;
}

void parse_field(const Node& node, world::FieldStructure& field) {
  node.expect_object({}, {"carpet_length_mm", "carpet_width_mm", "play_length_mm", "play_width_mm", "line_width_mm",
                          "lines"});
  const auto size = [&node](const char* key, double& out) {
    if (node.has(key)) out = node.child(key).positive("a length in mm");
  };
  size("carpet_length_mm", field.carpet_length_mm);
  size("carpet_width_mm", field.carpet_width_mm);
  size("play_length_mm", field.play_length_mm);
  size("play_width_mm", field.play_width_mm);
  size("line_width_mm", field.line_width_mm);
  if (field.play_length_mm > field.carpet_length_mm || field.play_width_mm > field.carpet_width_mm)
    node.fail("the playing area must fit on the carpet");
  const std::string lines = node.has("lines") ? node.child("lines").string() : "standard";
  if (lines == "standard") {
    world::add_standard_lines(field);
  } else if (lines != "none") {
    node.child("lines").fail("expected \"standard\" or \"none\"");
  }
}

ClutterBox parse_clutter(const Node& node) {
  node.expect_object({"id", "position", "width_mm", "depth_mm", "height_mm", "reflectance"}, {"facing_deg"});
  ClutterBox box;
  box.id = node.child("id").string();
  box.position = node.child("position").point();
  box.width_mm = node.child("width_mm").positive("a width in mm");
  box.depth_mm = node.child("depth_mm").positive("a depth in mm");
  box.height_mm = node.child("height_mm").positive("a height in mm");
  if (node.has("facing_deg")) box.facing_rad = deg_to_rad(node.child("facing_deg").number("an angle in degrees"));
  box.reflectance = node.child("reflectance").reflectance();
  return box;
}

world::Pose2D parse_pose(const Node& node) {
  if (!node.value.is_array() || node.value.size() != 3 ||
      !std::all_of(node.value.begin(), node.value.end(), [](const json& v) { return v.is_number(); }))
    node.fail("expected [x_mm, y_mm, theta_deg]");
  return {node.value[0].get<double>(), node.value[1].get<double>(), deg_to_rad(node.value[2].get<double>())};
}

LightingSchedule parse_lighting(const Node& node) {
  node.expect_object({"keyframes"}, {});
  const Node keys = node.child("keyframes");
  std::vector<LightingKeyframe> keyframes;
  for (std::size_t i = 0; i < keys.array_size(); ++i) {
    const Node key = keys.element(i);
    key.expect_object({"time_s", "lux", "cct_k"}, {"transition"});
    LightingKeyframe frame;
    frame.time_s = key.child("time_s").number("a time in seconds");
    frame.lighting.lux = key.child("lux").positive("an illuminance in lux");
    frame.lighting.cct_k = key.child("cct_k").number("a color temperature in K");
    if (frame.lighting.cct_k < kMinCctK || frame.lighting.cct_k > kMaxCctK)
      key.child("cct_k").fail("expected a color temperature in 1500..10000 K");
    if (i > 0 && !(frame.time_s > keyframes.back().time_s))
      key.child("time_s").fail("expected a time later than the keyframe before");
    if (key.has("transition")) {
      const std::string transition = key.child("transition").string();
      if (transition == "ramp") frame.transition = Transition::Ramp;
      else if (transition != "step") key.child("transition").fail("expected \"step\" or \"ramp\"");
    }
    keyframes.push_back(frame);
  }
  if (keyframes.empty()) keys.fail("expected at least one keyframe");
  return LightingSchedule(std::move(keyframes));
}

void parse_room(const Node& node, Room& room) {
  node.expect_object({}, {"length_mm", "width_mm", "wall_height_mm", "wall_reflectance", "floor_reflectance"});
  if (node.has("length_mm")) room.length_mm = node.child("length_mm").positive("a length in mm");
  if (node.has("width_mm")) room.width_mm = node.child("width_mm").positive("a width in mm");
  if (node.has("wall_height_mm")) room.wall_height_mm = node.child("wall_height_mm").positive("a height in mm");
  if (node.has("wall_reflectance")) room.wall_reflectance = node.child("wall_reflectance").reflectance();
  if (node.has("floor_reflectance")) room.floor_reflectance = node.child("floor_reflectance").reflectance();
}

void parse_light(const Node& node, LightGeometry& light) {
  node.expect_object({}, {"azimuth_deg", "elevation_deg", "ambient_share"});
  if (node.has("azimuth_deg")) light.azimuth_rad = deg_to_rad(node.child("azimuth_deg").number("an angle in degrees"));
  if (node.has("elevation_deg")) {
    const double elevation = node.child("elevation_deg").number("an angle in degrees");
    if (!(elevation > 0 && elevation <= 90)) node.child("elevation_deg").fail("expected an angle in (0, 90] degrees");
    light.elevation_rad = deg_to_rad(elevation);
  }
  if (node.has("ambient_share")) {
    const double share = node.child("ambient_share").number("a share in 0..1");
    if (!(share >= 0 && share <= 1)) node.child("ambient_share").fail("expected a share in 0..1");
    light.ambient_share = share;
  }
}

// Whether an upright footprint lies inside the room: a box of depth × width turned by `facing` (radians), or a
// circle when `radius` > 0.
bool inside_room(const Room& room, const Eigen::Vector2d& centre, double radius, double depth = 0, double width = 0,
                 double facing = 0) {
  const double c = std::abs(std::cos(facing)), s = std::abs(std::sin(facing));
  const double reach_x = std::max(radius, 0.5 * (c * depth + s * width));
  const double reach_y = std::max(radius, 0.5 * (s * depth + c * width));
  return std::abs(centre.x()) + reach_x < 0.5 * room.length_mm && std::abs(centre.y()) + reach_y < 0.5 * room.width_mm;
}

}  // namespace

Scenario parse_scenario(std::string_view json_text, const std::string& source_name) {
  json document;
  try {
    document = json::parse(json_text);
  } catch (const json::parse_error& error) {
    throw ScenarioError(source_name + ": not valid JSON: " + error.what());
  }
  const Node root{document, "", source_name};
  root.expect_object({"name", "seed", "objects", "start_poses"}, {"description", "field", "clutter", "room", "light", "lighting"});

  Scenario scenario;
  scenario.name = root.child("name").string();
  if (root.has("description")) scenario.description = root.child("description").string();
  const Node seed = root.child("seed");
  if (!seed.value.is_number_unsigned()) seed.fail("expected a non-negative integer");
  scenario.seed = seed.value.get<std::uint64_t>();

  if (root.has("field")) parse_field(root.child("field"), scenario.field);
  else world::add_standard_lines(scenario.field);
  if (root.has("room")) parse_room(root.child("room"), scenario.room);
  if (root.has("light")) parse_light(root.child("light"), scenario.light);
  if (scenario.room.length_mm <= scenario.field.carpet_length_mm || scenario.room.width_mm <= scenario.field.carpet_width_mm)
    (root.has("room") ? root.child("room") : root).fail("the room must be larger than the carpet");

  std::set<std::string> ids;
  const auto unique_id = [&ids](const Node& node, const std::string& id) {
    if (id.empty()) node.child("id").fail("expected a non-empty id");
    if (!ids.insert(id).second) node.child("id").fail("duplicate id \"" + id + "\"");
  };
  const Node objects = root.child("objects");
  for (std::size_t i = 0; i < objects.array_size(); ++i) {
    const Node node = objects.element(i);
    world::FieldObject object = parse_object(node);
    unique_id(node, object.id);
    if (!inside_room(scenario.room, object.position, object.radius_mm, object.depth_mm, object.width_mm, object.facing_rad))
      node.child("position").fail("the object lies outside the room");
    scenario.field.objects.push_back(std::move(object));
  }
  if (root.has("clutter")) {
    const Node clutter = root.child("clutter");
    for (std::size_t i = 0; i < clutter.array_size(); ++i) {
      const Node node = clutter.element(i);
      ClutterBox box = parse_clutter(node);
      unique_id(node, box.id);
      if (!inside_room(scenario.room, box.position, 0, box.depth_mm, box.width_mm, box.facing_rad))
        node.child("position").fail("the clutter lies outside the room");
      if (scenario.field.on_carpet(box.position)) node.child("position").fail("clutter must stand off the carpet");
      scenario.clutter.push_back(std::move(box));
    }
  }
  constexpr std::size_t kMaxSolids = 250;  // object ids must fit the 8-bit ground-truth image
  if (scenario.field.objects.size() + scenario.clutter.size() > kMaxSolids)
    root.fail("at most 250 objects and clutter boxes together");

  const Node poses = root.child("start_poses");
  const std::vector<world::Footprint> footprints = world::obstacle_footprints(scenario.field);
  for (std::size_t i = 0; i < poses.array_size(); ++i) {
    const world::Pose2D pose = parse_pose(poses.element(i));
    if (!scenario.field.on_carpet(pose.position())) poses.element(i).fail("the start pose lies off the carpet");
    if (world::distance_to_nearest(footprints, pose.position()) < kBodyRadiusMm)
      poses.element(i).fail("the start pose lies within " + std::to_string(static_cast<int>(kBodyRadiusMm)) +
                            " mm of a goal, beacon or robot: the body would stand in it");
    scenario.start_poses.push_back(pose);
  }
  if (scenario.start_poses.empty()) poses.fail("expected at least one start pose");

  if (root.has("lighting")) scenario.lighting = parse_lighting(root.child("lighting"));
  return scenario;
}

Scenario load_scenario(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) throw ScenarioError(path.string() + ": cannot open the scenario file");
  std::stringstream text;
  text << file.rdbuf();
  return parse_scenario(text.str(), path.string());
}

}  // namespace autocolor::scenario
