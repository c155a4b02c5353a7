#pragma once
// The field's objects as obstacles to the robot's body: the footprint each stands on, and how near a point or a
// straight walk comes to it. The ball rolls away when walked into, so it is no obstacle.

#include <vector>

#include <Eigen/Core>

#include "core/world/field.hpp"

namespace autocolor::world {

struct Footprint {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius_mm = 0;  // a disc (a beacon) when positive, else a box:
  Eigen::Vector2d half_size = Eigen::Vector2d::Zero();  // half the depth along `facing_rad`, half the width across
  double facing_rad = 0;

  // Distance (mm) from a point to the footprint; 0 inside it.
  double distance_to(const Eigen::Vector2d& point) const;
  // Distance (mm) from the straight segment a-b to the footprint; 0 when the segment enters it.
  double distance_to(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  // The corners of a convex polygon around the footprint whose sides all lie `clearance_mm` from it (a box grown
  // by the clearance; a disc's circumscribed octagon).
  std::vector<Eigen::Vector2d> corners_around(double clearance_mm) const;
};

// The footprints of the field's goals, beacons and robots.
std::vector<Footprint> obstacle_footprints(const FieldStructure& field);

// Distance (mm) from a point to the nearest footprint; infinity without any.
double distance_to_nearest(const std::vector<Footprint>& footprints, const Eigen::Vector2d& point);

}  // namespace autocolor::world
