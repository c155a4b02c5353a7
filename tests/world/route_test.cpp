#include "core/world/route.hpp"

#include <cmath>
#include <numbers>
#include <queue>
#include <random>

#include <gtest/gtest.h>

namespace autocolor::world {
namespace {

FieldObject box(Eigen::Vector2d at, double depth, double width, double facing_rad) {
  return {.id = "box", .kind = ObjectKind::Goal, .position = at, .width_mm = width, .depth_mm = depth,
          .height_mm = 300, .facing_rad = facing_rad};
}

FieldObject beacon(Eigen::Vector2d at) {
  return {.id = "beacon", .kind = ObjectKind::Beacon, .position = at, .radius_mm = 50};
}

FieldStructure open_field(std::vector<FieldObject> objects) {
  FieldStructure field;
  field.carpet_length_mm = 9000;
  field.carpet_width_mm = 7000;
  field.objects = std::move(objects);
  return field;
}

// The smallest distance from any point of the walk to any footprint, with the ends' own allowance.
double nearest_pass(const Router& router, const Eigen::Vector2d& from, const std::vector<Eigen::Vector2d>& way) {
  double nearest = std::numeric_limits<double>::infinity();
  Eigen::Vector2d at = from;
  for (const Eigen::Vector2d& next : way) {
    for (const Footprint& footprint : router.footprints()) nearest = std::min(nearest, footprint.distance_to(at, next));
    at = next;
  }
  return nearest;
}

TEST(Router, GoesStraightWhenNothingIsInTheWay) {
  const Router router(open_field({box({0, 1000}, 300, 800, 0)}));
  const auto way = router.waypoints({-1000, 0}, {1000, 0});
  ASSERT_EQ(way.size(), 1u);
  EXPECT_EQ(way[0], Eigen::Vector2d(1000, 0));
}

TEST(Router, PassesASquareByTwoCornersOfItsGrownSquare) {
  // A 400 mm square at the origin, clearance 100, slack 20: grown to half 320, the way is
  // (-1000, 0) → (-320, ±320) → (320, ±320) → (1000, 0): 2·hypot(680, 320) + 640.
  RouteOptions options;
  options.clearance_mm = 100;
  options.corner_slack_mm = 20;
  const Router router(open_field({box({0, 0}, 400, 400, 0)}), options);
  const auto way = router.waypoints({-1000, 0}, {1000, 0});
  ASSERT_EQ(way.size(), 3u);
  EXPECT_NEAR(std::abs(way[0].y()), 320, 1e-9);
  EXPECT_NEAR(way[0].x(), -320, 1e-9);
  EXPECT_NEAR(route_length({-1000, 0}, way), 2 * std::hypot(680, 320) + 640, 1e-9);
  EXPECT_GE(nearest_pass(router, {-1000, 0}, way), 100 - 1e-6);
}

TEST(Router, WalksAroundTheWallOfBackToBackGoals) {
  // heldout-6: two 300 × 800 goals back to back across the field's middle; the walk from one half to the other.
  const Router router(open_field({box({550, 200}, 300, 800, 0), box({240, 200}, 300, 800, std::numbers::pi)}));
  const Eigen::Vector2d from(-1200, -300), to(2400, 1500);
  const auto way = router.waypoints(from, to);
  EXPECT_GE(way.size(), 2u);
  EXPECT_GE(nearest_pass(router, from, way), 250 - 1e-6);
  // The wall spans x 90..700, y -200..600. No longer than by way of its two corners on the +y side grown by 270.
  const Eigen::Vector2d left(90 - 270, 600 + 270), right(700 + 270, 600 + 270);
  EXPECT_LE(route_length(from, way), (left - from).norm() + (right - left).norm() + (to - right).norm() + 1e-6);
  EXPECT_GE(route_length(from, way), (to - from).norm());
}

TEST(Router, LeavesAnObstacleItStartsNearWithoutComingNearer) {
  const Router router(open_field({box({0, 0}, 400, 400, 0)}));
  const Eigen::Vector2d from(-350, 0), to(1000, 0);  // 150 from the box, inside its 250 clearance
  const auto way = router.waypoints(from, to);
  EXPECT_GE(way.size(), 2u);
  EXPECT_GE(nearest_pass(router, from, way), 150 - 1e-6);
}

TEST(Router, GoesStraightWhenTheTargetIsWalledIn) {
  // Four boxes around (0, 0) whose clearance zones touch: no waypoint reaches the inside.
  const Router router(open_field({box({0, 400}, 200, 1000, std::numbers::pi / 2), box({0, -400}, 200, 1000, std::numbers::pi / 2),
                                  box({400, 0}, 200, 1000, 0), box({-400, 0}, 200, 1000, 0)}));
  const auto way = router.waypoints({2000, 0}, {0, 0});
  ASSERT_EQ(way.size(), 1u);
  EXPECT_EQ(way[0], Eigen::Vector2d(0, 0));
}

TEST(ShortenedLeg, StopsTheGivenLengthAlongTheWayWithTheEndsHeading) {
  const Pose2D from{100, -200, 2.0};
  const Pose2D end{100 + 3000, -200 + 4000, -1.0};  // 5 m away
  const Pose2D leg = shortened_leg(from, end, 1000);
  EXPECT_NEAR(leg.x, 100 + 600, 1e-9);
  EXPECT_NEAR(leg.y, -200 + 800, 1e-9);
  EXPECT_EQ(leg.theta, end.theta);
  const Pose2D near{600, -200, -1.0};  // 500 mm away: the leg is the end itself
  const Pose2D kept = shortened_leg(from, near, 1000);
  EXPECT_EQ(kept.x, near.x);
  EXPECT_EQ(kept.y, near.y);
  EXPECT_EQ(kept.theta, near.theta);
}

// Brute force: Dijkstra on a 16-connected 20 mm lattice whose edges are the walks `allowed` accepts.
template <typename Allowed>
double lattice_shortest(const Eigen::Vector2d& from, const Eigen::Vector2d& to, Allowed allowed) {
  constexpr double kStep = 20, kHalfX = 2200, kHalfY = 1700;
  const int nx = static_cast<int>(2 * kHalfX / kStep) + 1, ny = static_cast<int>(2 * kHalfY / kStep) + 1;
  const auto point = [&](int i, int j) { return Eigen::Vector2d(-kHalfX + i * kStep, -kHalfY + j * kStep); };
  const auto index = [&](const Eigen::Vector2d& p) {
    return std::pair{static_cast<int>(std::lround((p.x() + kHalfX) / kStep)), static_cast<int>(std::lround((p.y() + kHalfY) / kStep))};
  };
  std::vector<double> distance(static_cast<std::size_t>(nx * ny), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto [si, sj] = index(from);
  const auto [ti, tj] = index(to);
  distance[static_cast<std::size_t>(si * ny + sj)] = 0;
  open.push({0, si * ny + sj});
  const int moves[16][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1},
                            {2, 1}, {2, -1}, {-2, 1}, {-2, -1}, {1, 2}, {1, -2}, {-1, 2}, {-1, -2}};
  while (!open.empty()) {
    const auto [d, node] = open.top();
    open.pop();
    if (d > distance[static_cast<std::size_t>(node)]) continue;
    const int i = node / ny, j = node % ny;
    if (i == ti && j == tj) return d;
    for (const auto& move : moves) {
      const int a = i + move[0], b = j + move[1];
      if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
      if (!allowed(point(i, j), point(a, b))) continue;
      const double through = d + kStep * std::hypot(move[0], move[1]);
      double& best = distance[static_cast<std::size_t>(a * ny + b)];
      if (through < best) {
        best = through;
        open.push({through, a * ny + b});
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

// Whether the segment a-b enters the convex polygon (corners counter-clockwise): Cyrus-Beck clipping.
bool enters_polygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  double t_in = 0, t_out = 1;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d edge = polygon[(k + 1) % polygon.size()] - polygon[k];
    const Eigen::Vector2d outward(edge.y(), -edge.x());
    const double at_a = outward.dot(a - polygon[k]), slope = outward.dot(b - a);
    if (slope == 0) {
      if (at_a >= 0) return false;
    } else if (slope < 0) {
      t_in = std::max(t_in, -at_a / slope);
    } else {
      t_out = std::min(t_out, -at_a / slope);
    }
  }
  return t_in < t_out - 1e-9;
}

TEST(Router, IsTheShortestWayPastThePolygonsAndNearTheShortestPastTheRoundedClearance) {
  // Seeded scenes of three obstacles whose grown polygons stay apart, with ends outside them. The router's way
  // is exact for the polygons, so a 16-connected lattice past the polygons is never shorter (and at most ~2.7%
  // longer); past the rounded zones the true shortest is shorter still, by at most the polygons' corners.
  RouteOptions options;
  options.clearance_mm = 150;
  options.corner_slack_mm = 20;
  const double grown = options.clearance_mm + options.corner_slack_mm;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> across(-1500, 1500), along(-1100, 1100), size(100, 700), turn(0, std::numbers::pi);
  int scenes = 0, detours = 0;
  while (scenes < 12) {
    std::vector<FieldObject> objects;
    for (int k = 0; k < 3; ++k)
      objects.push_back(k == 2 ? beacon({across(rng), along(rng)}) : box({across(rng), along(rng)}, size(rng), size(rng), turn(rng)));
    const FieldStructure field = open_field(objects);
    const Router router(field, options);
    const std::vector<Footprint>& footprints = router.footprints();
    std::vector<std::vector<Eigen::Vector2d>> polygons;
    bool apart = true;
    for (std::size_t a = 0; a < footprints.size(); ++a) {
      polygons.push_back(footprints[a].corners_around(grown));
      for (std::size_t b = 0; b < a; ++b)
        for (const Eigen::Vector2d& corner : polygons[a])
          apart = apart && footprints[b].distance_to(corner) > 2 * grown;
    }
    const Eigen::Vector2d from(std::round(-2000 + 0 * across(rng)), std::round(along(rng) / 20) * 20);
    const Eigen::Vector2d to(2000, std::round(along(rng) / 20) * 20);
    const auto inside_any = [&](const Eigen::Vector2d& p) {
      for (const auto& polygon : polygons)
        if (enters_polygon(polygon, p, p + Eigen::Vector2d(1e-3, 0))) return true;
      return false;
    };
    if (!apart || inside_any(from) || inside_any(to)) continue;
    ++scenes;
    const auto way = router.waypoints(from, to);
    detours += way.size() > 1;
    const double length = route_length(from, way);
    const double past_polygons = lattice_shortest(from, to, [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      for (const auto& polygon : polygons)
        if (enters_polygon(polygon, a, b)) return false;
      return true;
    });
    const double past_rounded = lattice_shortest(from, to, [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      for (const Footprint& footprint : footprints)
        if (footprint.distance_to(a, b) < options.clearance_mm) return false;
      return true;
    });
    EXPECT_GE(nearest_pass(router, from, way), options.clearance_mm - 1e-6) << "scene " << scenes;
    EXPECT_LE(length, past_polygons + 1e-6) << "scene " << scenes;
    EXPECT_GE(length, past_polygons / 1.03) << "scene " << scenes;
    EXPECT_GE(length, past_rounded / 1.03) << "scene " << scenes;
    EXPECT_LE(length, past_rounded * 1.06) << "scene " << scenes;
  }
  EXPECT_GE(detours, 6);  // most scenes put something in the way
}

TEST(RouteOptions, NameWhatIsWrong) {
  RouteOptions options;
  options.clearance_mm = -1;
  EXPECT_THROW(Router(open_field({}), options), std::invalid_argument);
  EXPECT_EQ(options.validation_error(), "clearance_mm must not be negative");
}

}  // namespace
}  // namespace autocolor::world
