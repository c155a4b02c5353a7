#pragma once
// The field's structure the robot is given: where each object is, its shape and its color labels.
// Nothing here says how a color looks: that is what the robot learns.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/color/label.hpp"

namespace autocolor::world {

using color::FieldColor;

enum class ObjectKind { Beacon, Goal, Ball, Robot };

// One colored part of an object. Beacons have two stacked bands; other objects have one part.
struct ColorBand {
  FieldColor color = FieldColor::Pink;
  double bottom_mm = 0;  // height of the band's lower edge above the carpet
  double top_mm = 0;
};

// A solid object on or beside the field. Its shape follows from its kind:
//   Beacon: vertical cylinder of `radius_mm`, colored bands, a white pole below the lowest band.
//   Goal:   box `width_mm` wide (across its mouth) × `depth_mm` deep × `height_mm` high, mouth facing `facing_rad`.
//   Ball:   sphere of `radius_mm` resting on the carpet.
//   Robot:  box `width_mm` × `depth_mm` × `height_mm` (a distractor: another team's robot).
struct FieldObject {
  std::string id;  // unique, e.g. "beacon-pink-yellow", "goal-yellow"
  ObjectKind kind = ObjectKind::Beacon;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // mm, centre of the footprint
  std::vector<ColorBand> bands;                        // bottom to top
  double radius_mm = 0;
  double width_mm = 0, depth_mm = 0, height_mm = 0;
  double facing_rad = 0;
  bool is_landmark = true;  // used for localization (beacons, goals); the ball and robots are not

  double top_mm() const { return bands.empty() ? height_mm : bands.back().top_mm; }
  // Whether `color` appears on this object.
  bool has_color(FieldColor color) const;
};

// A painted white line: a straight segment or a circle (centre circle).
struct LineSegment {
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();
};
struct LineCircle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius_mm = 0;
};

struct FieldStructure {
  double carpet_length_mm = 6000, carpet_width_mm = 4000;  // the green carpet (the paper's 4 m × 6 m)
  double play_length_mm = 5400, play_width_mm = 3600;      // inside the boundary lines
  double line_width_mm = 25;
  std::vector<LineSegment> line_segments;
  std::vector<LineCircle> line_circles;
  std::vector<FieldObject> objects;

  const FieldObject* find(const std::string& id) const;
  std::vector<const FieldObject*> objects_with_color(FieldColor color) const;
  // Whether a field point (mm) lies on a painted line.
  bool on_line(const Eigen::Vector2d& point) const;
  // Distance (mm) from a field point to the nearest painted line's centre line; infinity without lines.
  double distance_to_nearest_line(const Eigen::Vector2d& point) const;
  bool on_carpet(const Eigen::Vector2d& point) const;
};

// The standard legged-league markings (boundary, centre line and circle, penalty boxes) for a field size.
void add_standard_lines(FieldStructure& field, double penalty_depth_mm = 650, double penalty_width_mm = 1300,
                        double centre_circle_radius_mm = 180);

}  // namespace autocolor::world
