#include "core/world/route.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace autocolor::world {
namespace {

// How much nearer than its allowance a walk may pass an obstacle: rounding, not room.
constexpr double kToleranceMm = 1e-6;

}  // namespace

std::string RouteOptions::validation_error() const {
  if (!(clearance_mm >= 0)) return "clearance_mm must not be negative";
  if (!(corner_slack_mm > 0)) return "corner_slack_mm must be positive";
  if (!(carpet_margin_mm >= 0)) return "carpet_margin_mm must not be negative";
  if (!(standing_clearance_mm >= 0)) return "standing_clearance_mm must not be negative";
  return {};
}

Router::Router(const FieldStructure& field, const RouteOptions& options)
    : options_(options), footprints_(obstacle_footprints(field)) {
  if (const std::string problem = options.validation_error(); !problem.empty())
    throw std::invalid_argument("route options: " + problem);
  const double reach_x = 0.5 * field.carpet_length_mm - options.carpet_margin_mm;
  const double reach_y = 0.5 * field.carpet_width_mm - options.carpet_margin_mm;
  for (const Footprint& footprint : footprints_)
    for (const Eigen::Vector2d& corner : footprint.corners_around(options.clearance_mm + options.corner_slack_mm))
      if (std::abs(corner.x()) <= reach_x && std::abs(corner.y()) <= reach_y &&
          distance_to_nearest(footprints_, corner) >= options.clearance_mm)
        corners_.push_back(corner);
  corners_see_.assign(corners_.size(), std::vector<char>(corners_.size(), 0));
  for (std::size_t i = 0; i < corners_.size(); ++i)
    for (std::size_t j = i + 1; j < corners_.size(); ++j)
      corners_see_[i][j] = corners_see_[j][i] = clear(corners_[i], corners_[j]);
}

bool Router::clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  for (const Footprint& footprint : footprints_) {
    const double allowance =
        std::min({options_.clearance_mm, footprint.distance_to(a), footprint.distance_to(b)}) - kToleranceMm;
    if (footprint.distance_to(a, b) < allowance) return false;
  }
  return true;
}

bool Router::can_stand(const Eigen::Vector2d& point) const {
  return distance_to_nearest(footprints_, point) >= options_.standing_clearance_mm;
}

std::vector<Eigen::Vector2d> Router::waypoints(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
  if (clear(from, to)) return {to};
  // Nodes: the corners, then `from`, then `to`.
  const std::size_t n = corners_.size(), source = n, target = n + 1;
  const auto position = [&](std::size_t node) { return node < n ? corners_[node] : node == source ? from : to; };
  std::vector<char> from_sees(n), to_sees(n);
  for (std::size_t i = 0; i < n; ++i) {
    from_sees[i] = clear(from, corners_[i]);
    to_sees[i] = clear(corners_[i], to);
  }
  const auto connected = [&](std::size_t a, std::size_t b) -> bool {
    if (a > b) std::swap(a, b);
    if (b < n) return corners_see_[a][b];
    if (a < n) return b == source ? from_sees[a] : to_sees[a];
    return false;  // from-to was not clear
  };
  std::vector<double> distance(n + 2, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> previous(n + 2, n + 2);
  std::vector<char> settled(n + 2, 0);
  distance[source] = 0;
  for (;;) {
    std::size_t nearest = n + 2;
    for (std::size_t node = 0; node < n + 2; ++node)
      if (!settled[node] && std::isfinite(distance[node]) && (nearest == n + 2 || distance[node] < distance[nearest]))
        nearest = node;
    if (nearest == n + 2 || nearest == target) break;
    settled[nearest] = 1;
    for (std::size_t node = 0; node < n + 2; ++node) {
      if (settled[node] || !connected(nearest, node)) continue;
      const double through = distance[nearest] + (position(node) - position(nearest)).norm();
      if (through < distance[node]) {
        distance[node] = through;
        previous[node] = nearest;
      }
    }
  }
  if (!std::isfinite(distance[target])) return {to};
  std::vector<Eigen::Vector2d> way;
  for (std::size_t node = target; node != source; node = previous[node]) way.push_back(position(node));
  std::reverse(way.begin(), way.end());
  return way;
}

std::vector<Pose2D> leg_ends(const std::vector<Eigen::Vector2d>& waypoints, const Pose2D& to) {
  std::vector<Pose2D> ends;
  for (std::size_t leg = 0; leg + 1 < waypoints.size(); ++leg) {
    const Eigen::Vector2d onwards = waypoints[leg + 1] - waypoints[leg];
    ends.push_back({waypoints[leg].x(), waypoints[leg].y(), std::atan2(onwards.y(), onwards.x())});
  }
  ends.push_back(to);
  return ends;
}

Pose2D next_leg(const Router& router, const Pose2D& from, const Pose2D& to) {
  return leg_ends(router.waypoints(from.position(), to.position()), to).front();
}

Pose2D shortened_leg(const Pose2D& from, const Pose2D& end, double max_length_mm) {
  assert(max_length_mm > 0);
  const Eigen::Vector2d way = end.position() - from.position();
  const double length = way.norm();
  if (length <= max_length_mm) return end;
  const Eigen::Vector2d point = from.position() + way * (max_length_mm / length);
  return {point.x(), point.y(), end.theta};
}

double route_length(const Eigen::Vector2d& from, const std::vector<Eigen::Vector2d>& waypoints) {
  double length = 0;
  Eigen::Vector2d at = from;
  for (const Eigen::Vector2d& next : waypoints) {
    length += (next - at).norm();
    at = next;
  }
  return length;
}

}  // namespace autocolor::world
