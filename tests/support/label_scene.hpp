#pragma once
// Test scenes without the simulator: the legged-league field and a ray-cast label image of it as the
// camera model sees it (per-pixel ground-truth labels and object indices; no light, no noise).

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>

#include "core/color/label.hpp"
#include "core/color/ycbcr.hpp"
#include "core/world/camera.hpp"
#include "core/world/field.hpp"

namespace autocolor::test {

using color::FieldColor;

// The paper's field: 6 m × 4 m carpet, four two-colored beacons beside the sidelines, a goal at each end, a ball.
// Beacons: 100 mm across, white pole up to 200 mm, then two 100 mm bands. Goals: 800 wide, 300 deep, 300 high.
inline world::FieldStructure legged_league_field() {
  world::FieldStructure field;
  world::add_standard_lines(field);
  auto beacon = [&field](std::string id, double x, double y, FieldColor bottom, FieldColor top) {
    world::FieldObject object;
    object.id = std::move(id);
    object.kind = world::ObjectKind::Beacon;
    object.position = {x, y};
    object.radius_mm = 50;
    object.bands = {{bottom, 200, 300}, {top, 300, 400}};
    field.objects.push_back(object);
  };
  beacon("beacon-pink-over-yellow", 1350, 1950, FieldColor::Yellow, FieldColor::Pink);
  beacon("beacon-yellow-over-pink", 1350, -1950, FieldColor::Pink, FieldColor::Yellow);
  beacon("beacon-pink-over-blue", -1350, 1950, FieldColor::Blue, FieldColor::Pink);
  beacon("beacon-blue-over-pink", -1350, -1950, FieldColor::Pink, FieldColor::Blue);
  auto goal = [&field](std::string id, double x, FieldColor color, double facing) {
    world::FieldObject object;
    object.id = std::move(id);
    object.kind = world::ObjectKind::Goal;
    object.position = {x, 0};
    object.width_mm = 800;
    object.depth_mm = 300;
    object.height_mm = 300;
    object.facing_rad = facing;
    object.bands = {{color, 0, 300}};
    field.objects.push_back(object);
  };
  goal("goal-yellow", 2850, FieldColor::Yellow, std::numbers::pi);
  goal("goal-blue", -2850, FieldColor::Blue, 0);
  world::FieldObject ball;
  ball.id = "ball";
  ball.kind = world::ObjectKind::Ball;
  ball.position = {500, -300};
  ball.radius_mm = 42.5;
  ball.bands = {{FieldColor::Orange, 0, 85}};
  ball.is_landmark = false;
  field.objects.push_back(ball);
  return field;
}

struct LabelScene {
  color::LabelImage labels;  // kUnknownLabel off the carpet and above the horizon
  cv::Mat1s object_index;    // index into FieldStructure::objects, -1 for carpet, lines and background
};

// Written apart from core/learning/internal/ray_cast on purpose: structure_view_test checks core's ray caster
// against this one, so the textbook formulas they share (slab test, sphere quadratic) stay two copies.
namespace internal {
struct Hit {
  double distance = std::numeric_limits<double>::infinity();
  color::Label label = color::kUnknownLabel;
  int object = -1;
};

// The band color at a height on an object, white below its lowest band (a beacon's pole).
inline color::Label label_at_height(const world::FieldObject& object, double z) {
  for (const world::ColorBand& band : object.bands)
    if (z >= band.bottom_mm && z <= band.top_mm) return color::label_of(band.color);
  return color::label_of(FieldColor::White);
}

// Ray from `origin` along unit `ray` against a vertical cylinder's side (0 ≤ z ≤ top).
inline std::optional<double> hit_cylinder(const Eigen::Vector3d& origin, const Eigen::Vector3d& ray,
                                          const Eigen::Vector2d& centre, double radius, double top) {
  const Eigen::Vector2d o = origin.head<2>() - centre, d = ray.head<2>();
  const double a = d.squaredNorm(), b = 2 * o.dot(d), c = o.squaredNorm() - radius * radius;
  const double discriminant = b * b - 4 * a * c;
  if (a < 1e-12 || discriminant < 0) return std::nullopt;
  const double t = (-b - std::sqrt(discriminant)) / (2 * a);
  const double z = origin.z() + t * ray.z();
  if (t <= 0 || z < 0 || z > top) return std::nullopt;
  return t;
}

inline std::optional<double> hit_sphere(const Eigen::Vector3d& origin, const Eigen::Vector3d& ray,
                                        const Eigen::Vector3d& centre, double radius) {
  const Eigen::Vector3d o = origin - centre;
  const double b = o.dot(ray), c = o.squaredNorm() - radius * radius, discriminant = b * b - c;
  if (discriminant < 0) return std::nullopt;
  const double t = -b - std::sqrt(discriminant);
  if (t <= 0) return std::nullopt;
  return t;
}

// Slab test against a box on the carpet, width across `facing`'s normal, depth along it.
inline std::optional<double> hit_box(const Eigen::Vector3d& origin, const Eigen::Vector3d& ray,
                                     const world::FieldObject& box) {
  const double c = std::cos(box.facing_rad), s = std::sin(box.facing_rad);
  const Eigen::Vector3d o(c * (origin.x() - box.position.x()) + s * (origin.y() - box.position.y()),
                          -s * (origin.x() - box.position.x()) + c * (origin.y() - box.position.y()), origin.z());
  const Eigen::Vector3d d(c * ray.x() + s * ray.y(), -s * ray.x() + c * ray.y(), ray.z());
  const Eigen::Vector3d low(-0.5 * box.depth_mm, -0.5 * box.width_mm, 0),
      high(0.5 * box.depth_mm, 0.5 * box.width_mm, box.height_mm);
  double enter = 0, leave = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(d[axis]) < 1e-12) {
      if (o[axis] < low[axis] || o[axis] > high[axis]) return std::nullopt;
      continue;
    }
    double t0 = (low[axis] - o[axis]) / d[axis], t1 = (high[axis] - o[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
  }
  if (enter > leave || enter <= 0) return std::nullopt;
  return enter;
}
}  // namespace internal

// Ray-casts each pixel centre through the camera model: objects first (nearest wins), then the carpet.
inline LabelScene render_label_scene(const world::FieldStructure& field, const world::CameraIntrinsics& intrinsics,
                                     const world::CameraPose& camera) {
  LabelScene scene{color::LabelImage(intrinsics.height, intrinsics.width, color::kUnknownLabel),
                   cv::Mat1s(intrinsics.height, intrinsics.width, static_cast<short>(-1))};
  for (int v = 0; v < intrinsics.height; ++v) {
    for (int u = 0; u < intrinsics.width; ++u) {
      const Eigen::Vector3d ray = world::pixel_ray(intrinsics, camera, u + 0.5, v + 0.5);
      internal::Hit nearest;
      for (std::size_t i = 0; i < field.objects.size(); ++i) {
        const world::FieldObject& object = field.objects[i];
        std::optional<double> t;
        switch (object.kind) {
          case world::ObjectKind::Beacon:
            t = internal::hit_cylinder(camera.position, ray, object.position, object.radius_mm, object.top_mm());
            break;
          case world::ObjectKind::Ball:
            t = internal::hit_sphere(camera.position, ray, {object.position.x(), object.position.y(), object.radius_mm},
                                     object.radius_mm);
            break;
          case world::ObjectKind::Goal:
          case world::ObjectKind::Robot:
            t = internal::hit_box(camera.position, ray, object);
            break;
        }
        if (t && *t < nearest.distance) {
          const double z = camera.position.z() + *t * ray.z();
          nearest = {*t, internal::label_at_height(object, z), static_cast<int>(i)};
        }
      }
      if (nearest.object < 0 && ray.z() < -1e-9) {
        const Eigen::Vector3d ground = camera.position - (camera.position.z() / ray.z()) * ray;
        if (field.on_carpet(ground.head<2>()))
          nearest.label = color::label_of(field.on_line(ground.head<2>()) ? FieldColor::White : FieldColor::Green);
      }
      scene.labels(v, u) = nearest.label;
      scene.object_index(v, u) = static_cast<short>(nearest.object);
    }
  }
  return scene;
}

}  // namespace autocolor::test
