#pragma once
// The robot's way around the field's obstacles. A walk is a straight line; where it would pass an obstacle nearer
// than the body's clearance, the robot goes by way of points around the obstacles instead. The way is the
// shortest over the visibility graph of the corners of polygons grown around each footprint (Dijkstra): exact
// for those polygons, a little longer than the shortest way past the rounded clearance zones.
//
// - A corner off the carpet or within the clearance of another obstacle is no waypoint.
// - An end of the way may stand nearer an obstacle than the clearance (a look can stand closer than a walk
//   passes): the legs from it need only keep the distance it already has.
// - When no way exists (an end is walled in), the way is the straight line.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/world/field.hpp"
#include "core/world/obstacles.hpp"
#include "core/world/pose.hpp"

namespace autocolor::world {

struct RouteOptions {
  // Between the body's centre and an obstacle while walking: the ERS-7's half width (90 mm) and its head and
  // legs when turning, plus the pose error of a walk.
  double clearance_mm = 250;
  double corner_slack_mm = 20;  // the polygons' sides lie this much beyond the clearance
  double carpet_margin_mm = 150;  // waypoints keep this far inside the carpet's edge
  // Where the robot can stand at all: the body's 110 mm (the simulator's collision disc) and the gait's sway.
  double standing_clearance_mm = 150;

  std::string validation_error() const;  // empty when valid
};

class Router {
 public:
  // Throws std::invalid_argument for invalid options.
  explicit Router(const FieldStructure& field, const RouteOptions& options = {});

  // The waypoints after `from`, the last one `to`.
  std::vector<Eigen::Vector2d> waypoints(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;
  // Whether the straight walk a-b keeps the clearance from every obstacle, or where an end stands nearer one,
  // that end's distance.
  bool clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  // Whether the body's centre can stand at `point`: far enough from every obstacle.
  bool can_stand(const Eigen::Vector2d& point) const;
  const std::vector<Footprint>& footprints() const { return footprints_; }

 private:
  RouteOptions options_;
  std::vector<Footprint> footprints_;
  std::vector<Eigen::Vector2d> corners_;  // the waypoints there can be
  std::vector<std::vector<char>> corners_see_;  // corners_see_[i][j]: the walk between corners i and j is clear
};

// The poses the legs of a walk along `waypoints` (the router's, ending at `to`'s position) end at: each waypoint
// facing the next one (an Aibo walks fastest forwards), then `to`.
std::vector<Pose2D> leg_ends(const std::vector<Eigen::Vector2d>& waypoints, const Pose2D& to);

// Where a walk from `from` to `to` goes next: the end of its first leg.
Pose2D next_leg(const Router& router, const Pose2D& from, const Pose2D& to);

// The end of a leg at most `max_length_mm` long towards `end`: `end` when it is that near, else the point that far
// along the way with `end`'s heading (the same turn as walking to `end` in one leg, made on the first).
Pose2D shortened_leg(const Pose2D& from, const Pose2D& end, double max_length_mm);

// A route's length (mm) from `from` through `waypoints`.
double route_length(const Eigen::Vector2d& from, const std::vector<Eigen::Vector2d>& waypoints);

}  // namespace autocolor::world
