#include "robot/sim/scene.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace autocolor::sim {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr float kGroundCellMm = 50;

std::uint8_t material_of(color::FieldColor color) { return color::label_of(color); }

std::vector<GroundShadow> ground_shadows(const scenario::Scenario& scenario) {
  // Shadows fall away from the light; their offset grows with the height of what casts them.
  const float cot_elevation = static_cast<float>(1.0 / std::tan(scenario.light.elevation_rad));
  const Eigen::Vector2f away(-static_cast<float>(std::cos(scenario.light.azimuth_rad)),
                             -static_cast<float>(std::sin(scenario.light.azimuth_rad)));
  std::vector<GroundShadow> shadows;
  for (const world::FieldObject& object : scenario.field.objects) {
    const Eigen::Vector2f centre = object.position.cast<float>();
    switch (object.kind) {
      case world::ObjectKind::Ball: {
        const auto r = static_cast<float>(object.radius_mm);
        shadows.push_back({centre + away * r * cot_elevation, 0.7f * r, 0.55f});
        break;
      }
      case world::ObjectKind::Beacon: {
        const auto r = static_cast<float>(object.radius_mm);
        shadows.push_back({centre + away * 1.5f * r, 1.6f * r, 0.35f});
        break;
      }
      case world::ObjectKind::Robot:
        shadows.push_back({centre + away * 60.f, 0.45f * static_cast<float>(std::min(object.width_mm, object.depth_mm)), 0.4f});
        break;
      case world::ObjectKind::Goal:
        break;  // stands mostly off the carpet; its own faces carry the shading
    }
  }
  return shadows;
}

float distance_to_circle(const Eigen::Vector2f& p, const Eigen::Vector2f& centre, float radius) {
  return std::abs((p - centre).norm() - radius);
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
GroundIndex::GroundIndex(const world::FieldStructure& field, const std::vector<GroundShadow>& shadows,
                         const scenario::Room& room)
    : half_line_width_(0.5f * static_cast<float>(field.line_width_mm)),
      grid_{-0.5f * static_cast<float>(room.length_mm), -0.5f * static_cast<float>(room.width_mm), 1.0f / kGroundCellMm,
            static_cast<std::int32_t>(std::ceil(room.length_mm / kGroundCellMm)),
            static_cast<std::int32_t>(std::ceil(room.width_mm / kGroundCellMm))},
      shadows_(shadows) {
  for (const world::LineSegment& s : field.line_segments) {
    const Eigen::Vector2f from = s.from.cast<float>(), along = (s.to - s.from).cast<float>();
    const float length_squared = along.squaredNorm();
    segments_.push_back({from, along, length_squared > 0 ? 1.0f / length_squared : 0.0f});
  }
  for (const world::LineCircle& c : field.line_circles)
    circles_.push_back({c.centre.cast<float>(), static_cast<float>(c.radius_mm)});

  // A primitive is listed in every cell whose centre lies within reach of it plus half the cell's diagonal.
  const float cell_reach = 0.5f * kGroundCellMm * std::sqrt(2.0f) + 1.0f;
  cells_.resize(static_cast<std::size_t>(grid_.columns) * static_cast<std::size_t>(grid_.rows));
  for (int row = 0; row < grid_.rows; ++row) {
    for (int column = 0; column < grid_.columns; ++column) {
      const Eigen::Vector2f centre(grid_.origin_x + (static_cast<float>(column) + 0.5f) * kGroundCellMm,
                                   grid_.origin_y + (static_cast<float>(row) + 0.5f) * kGroundCellMm);
      Cell& cell = cells_[static_cast<std::size_t>(row) * static_cast<std::size_t>(grid_.columns) + static_cast<std::size_t>(column)];
      cell.first_line = static_cast<std::uint32_t>(line_entries_.size());
      for (std::size_t i = 0; i < segments_.size(); ++i) {
        const Segment& s = segments_[i];
        const float t = std::clamp((centre - s.from).dot(s.along) * s.inverse_length_squared, 0.0f, 1.0f);
        if ((s.from + t * s.along - centre).norm() <= half_line_width_ + cell_reach)
          line_entries_.push_back(static_cast<std::uint32_t>(i));
      }
      for (std::size_t k = 0; k < circles_.size(); ++k)
        if (distance_to_circle(centre, circles_[k].centre, circles_[k].radius) <= half_line_width_ + cell_reach)
          line_entries_.push_back(static_cast<std::uint32_t>(segments_.size() + k));
      cell.line_count = static_cast<std::uint32_t>(line_entries_.size()) - cell.first_line;
      cell.first_shadow = static_cast<std::uint32_t>(shadow_entries_.size());
      for (std::size_t k = 0; k < shadows_.size(); ++k)
        if ((shadows_[k].centre - centre).norm() <= 3.0f * shadows_[k].sigma + cell_reach)
          shadow_entries_.push_back(static_cast<std::uint32_t>(k));
      cell.shadow_count = static_cast<std::uint32_t>(shadow_entries_.size()) - cell.first_shadow;
    }
  }
}

const GroundIndex::Cell* GroundIndex::cell_at(float x, float y) const {
  const std::int32_t index = grid_.cell_index(x, y);
  return index == kNoCell ? nullptr : &cells_[static_cast<std::size_t>(index)];
}

bool GroundIndex::on_line(float x, float y) const {
  const Cell* cell = cell_at(x, y);
  return cell != nullptr && on_line_in(*cell, x, y);
}

float GroundIndex::shadow_factor(float x, float y) const {
  const Cell* cell = cell_at(x, y);
  return cell == nullptr ? 1.0f : shadow_factor_in(*cell, x, y);
}

GroundIndex::Paint GroundIndex::paint_in(std::int32_t cell_index, float x, float y) const {
  if (cell_index == kNoCell) return {false, 1.0f};
  const Cell& cell = cells_[static_cast<std::size_t>(cell_index)];
  return {on_line_in(cell, x, y), shadow_factor_in(cell, x, y)};
}

bool GroundIndex::on_line_in(const Cell& cell, float x, float y) const {
  const Eigen::Vector2f p(x, y);
  for (std::uint32_t e = cell.first_line; e < cell.first_line + cell.line_count; ++e) {
    const std::uint32_t index = line_entries_[e];
    if (index < segments_.size()) {
      const Segment& s = segments_[index];
      const float t = std::clamp((p - s.from).dot(s.along) * s.inverse_length_squared, 0.0f, 1.0f);
      if ((s.from + t * s.along - p).squaredNorm() <= half_line_width_ * half_line_width_) return true;
    } else {
      const Circle& c = circles_[index - segments_.size()];
      if (distance_to_circle(p, c.centre, c.radius) <= half_line_width_) return true;
    }
  }
  return false;
}

float GroundIndex::shadow_factor_in(const Cell& cell, float x, float y) const {
  float factor = 1.0f;
  for (std::uint32_t e = cell.first_shadow; e < cell.first_shadow + cell.shadow_count; ++e) {
    const GroundShadow& s = shadows_[shadow_entries_[e]];
    const float d2 = (Eigen::Vector2f(x, y) - s.centre).squaredNorm();
    factor *= 1.0f - s.strength * std::exp(-d2 / (2.0f * s.sigma * s.sigma));
  }
  return factor;
}

// ---------------------------------------------------------------------------------------------------------------
Scene::Scene(const scenario::Scenario& scenario)
    : field_(scenario.field),
      room_(scenario.room),
      light_direction_(static_cast<float>(std::cos(scenario.light.elevation_rad) * std::cos(scenario.light.azimuth_rad)),
                       static_cast<float>(std::cos(scenario.light.elevation_rad) * std::sin(scenario.light.azimuth_rad)),
                       static_cast<float>(std::sin(scenario.light.elevation_rad))),
      ambient_share_(static_cast<float>(scenario.light.ambient_share)),
      direct_scale_(static_cast<float>((1.0 - scenario.light.ambient_share) / std::sin(scenario.light.elevation_rad))),
      materials_(field_color_materials()),
      shadows_(ground_shadows(scenario)),
      ground_(scenario.field, shadows_, scenario.room) {
  materials_.push_back({scenario.room.floor_reflectance.cast<float>(), color::kUnknownLabel});
  materials_.push_back({scenario.room.wall_reflectance.cast<float>(), color::kUnknownLabel});
  assert(materials_.size() == kFirstClutterMaterial);

  std::uint8_t id = kFirstObjectId;
  for (const world::FieldObject& object : scenario.field.objects) {
    const Eigen::Vector2f centre = object.position.cast<float>();
    const std::uint8_t body = material_of(object.bands.front().color);
    switch (object.kind) {
      case world::ObjectKind::Beacon: {
        CylinderSolid cylinder{centre, static_cast<float>(object.radius_mm), static_cast<float>(object.top_mm()), {}, id};
        for (const world::ColorBand& band : object.bands) {
          if (band.bottom_mm > (cylinder.bands.empty() ? 0.0 : cylinder.bands.back().first))
            cylinder.bands.emplace_back(static_cast<float>(band.bottom_mm), material_of(color::FieldColor::White));
          cylinder.bands.emplace_back(static_cast<float>(band.top_mm), material_of(band.color));
        }
        cylinders_.push_back(std::move(cylinder));
        break;
      }
      case world::ObjectKind::Ball:
        spheres_.push_back({Eigen::Vector3f(centre.x(), centre.y(), static_cast<float>(object.radius_mm)),
                            static_cast<float>(object.radius_mm), body, id});
        break;
      case world::ObjectKind::Goal:
      case world::ObjectKind::Robot:
        boxes_.push_back({centre, static_cast<float>(std::cos(object.facing_rad)), static_cast<float>(std::sin(object.facing_rad)),
                          Eigen::Vector3f(0.5f * static_cast<float>(object.depth_mm), 0.5f * static_cast<float>(object.width_mm),
                                          0.5f * static_cast<float>(object.height_mm)),
                          body, id});
        break;
    }
    ++id;
  }
  for (const scenario::ClutterBox& clutter : scenario.clutter) {
    const auto material = static_cast<std::uint8_t>(materials_.size());
    materials_.push_back({clutter.reflectance.cast<float>(), color::kUnknownLabel});
    boxes_.push_back({clutter.position.cast<float>(), static_cast<float>(std::cos(clutter.facing_rad)),
                      static_cast<float>(std::sin(clutter.facing_rad)),
                      Eigen::Vector3f(0.5f * static_cast<float>(clutter.depth_mm), 0.5f * static_cast<float>(clutter.width_mm),
                                      0.5f * static_cast<float>(clutter.height_mm)),
                      material, id++});
  }
}

float Scene::shade(const Eigen::Vector3f& unit_normal) const {
  return ambient_share_ + direct_scale_ * std::max(0.0f, unit_normal.dot(light_direction_));
}

namespace {

constexpr std::int32_t kWallHit = -2;

// What the first background pass needs, by value so that nothing it reads can alias what it writes.
struct RoomView {
  float ox, oy, oz;  // the rays' origin
  float half_length, half_width, wall_height, ceiling_shade;
  float shade_east, shade_west, shade_north, shade_south;  // each wall's light, seen from inside the room
  GroundIndex::Grid grid;
};

// Branch-free so it vectorises: where each ray meets the walls and the ground. Wall and ceiling hits are complete
// here (t, shade); a ground hit leaves its grid cell (kNoCell outside the grid, kWallHit for walls) for the paint.
// Both sides of each choice are computed, then one is selected.
void first_hits(const RoomView room, const float* __restrict dx, const float* __restrict dy, const float* __restrict dz,
                int count, float* __restrict t, float* __restrict shade, std::int32_t* __restrict cell) {
  const float to_east = room.half_length - room.ox, to_west = -room.half_length - room.ox;
  const float to_north = room.half_width - room.oy, to_south = -room.half_width - room.oy;
  for (int i = 0; i < count; ++i) {
    const bool east = dx[i] > 0, north = dy[i] > 0;
    const float to_x = (east ? to_east : to_west) / dx[i], to_y = (north ? to_north : to_south) / dy[i];
    const float to_ground = -room.oz / dz[i];
    const float tx = dx[i] != 0 ? to_x : kInfinity;
    const float ty = dy[i] != 0 ? to_y : kInfinity;
    const float t_wall = std::min(tx, ty);
    const float t_ground = dz[i] < 0 ? to_ground : kInfinity;
    const float z = room.oz + t_wall * dz[i];
    const float wall_shade = tx < ty ? (east ? room.shade_east : room.shade_west) : (north ? room.shade_north : room.shade_south);
    shade[i] = z > room.wall_height ? room.ceiling_shade : wall_shade;
    const bool ground = t_ground < t_wall;
    const float t_safe = ground ? t_ground : 0.0f;  // keeps the cell's arithmetic finite for wall hits
    const std::int32_t ground_cell = room.grid.cell_index(room.ox + t_safe * dx[i], room.oy + t_safe * dy[i]);
    t[i] = ground ? t_ground : t_wall;
    cell[i] = ground ? ground_cell : kWallHit;
  }
}

}  // namespace

template <typename PaintAt>
void Scene::trace_background_row_with(const Eigen::Vector3f& o, const float* dx, const float* dy, const float* dz,
                                      int count, const BackgroundRow& out, PaintAt paint_at) const {
  // The ceiling is lit only by what the room reflects.
  first_hits({o.x(), o.y(), o.z(), 0.5f * static_cast<float>(room_.length_mm), 0.5f * static_cast<float>(room_.width_mm),
              static_cast<float>(room_.wall_height_mm), ambient_share_, shade({-1, 0, 0}), shade({1, 0, 0}),
              shade({0, -1, 0}), shade({0, 1, 0}), ground_.grid()},
             dx, dy, dz, count, out.t, out.shade, out.cell);
  const float half_carpet_length = 0.5f * static_cast<float>(field_.carpet_length_mm);
  const float half_carpet_width = 0.5f * static_cast<float>(field_.carpet_width_mm);
  for (int i = 0; i < count; ++i) {
    if (out.cell[i] == kWallHit) {
      out.material[i] = kWallMaterial;
      out.id[i] = kBackgroundId;
      continue;
    }
    const float x = o.x() + out.t[i] * dx[i], y = o.y() + out.t[i] * dy[i];
    const GroundIndex::Paint paint = paint_at(x, y, out.cell[i]);
    out.shade[i] = paint.shadow_factor;
    if (std::abs(x) > half_carpet_length || std::abs(y) > half_carpet_width) {
      out.material[i] = kFloorMaterial;
      out.id[i] = kBackgroundId;
    } else if (paint.on_line) {
      out.material[i] = material_of(color::FieldColor::White);
      out.id[i] = kLineId;
    } else {
      out.material[i] = material_of(color::FieldColor::Green);
      out.id[i] = kCarpetId;
    }
  }
}

void Scene::trace_background_row(const Eigen::Vector3f& origin, const float* dx, const float* dy, const float* dz,
                                 int count, const BackgroundRow& out) const {
  trace_background_row_with(origin, dx, dy, dz, count, out,
                            [this](float x, float y, std::int32_t cell) { return ground_.paint_in(cell, x, y); });
}

SurfaceHit Scene::trace_background_exact(const Ray& ray) const {
  SurfaceHit hit;
  std::int32_t cell = 0;
  trace_background_row_with(ray.origin, &ray.direction.x(), &ray.direction.y(), &ray.direction.z(), 1,
                            {&hit.t, &hit.shade, &hit.material, &hit.id, &cell}, [this](float x, float y, std::int32_t) {
                              return GroundIndex::Paint{field_.on_line(Eigen::Vector2d(x, y)), ground_.shadow_factor(x, y)};
                            });
  return hit;
}

bool Scene::intersect(const CylinderSolid& solid, const Ray& ray, SurfaceHit& hit) const {
  const float ox = ray.origin.x() - solid.centre.x(), oy = ray.origin.y() - solid.centre.y();
  const float dx = ray.direction.x(), dy = ray.direction.y();
  const float a = dx * dx + dy * dy;
  if (a <= 0) return false;
  const float b = ox * dx + oy * dy;
  const float c = ox * ox + oy * oy - solid.radius * solid.radius;
  const float discriminant = b * b - a * c;
  if (discriminant < 0) return false;
  const float t = (-b - std::sqrt(discriminant)) / a;  // the near side; the camera is never inside a beacon
  if (t <= 0 || t >= hit.t) return false;
  const float z = ray.origin.z() + t * ray.direction.z();
  if (z < 0 || z > solid.top) return false;
  std::uint8_t material = solid.bands.back().second;
  for (const auto& [upper, band_material] : solid.bands) {
    if (z <= upper) {
      material = band_material;
      break;
    }
  }
  const Eigen::Vector3f normal((ox + t * dx) / solid.radius, (oy + t * dy) / solid.radius, 0.0f);
  hit = {t, shade(normal), material, solid.id};
  return true;
}

bool Scene::intersect(const BoxSolid& solid, const Ray& ray, SurfaceHit& hit) const {
  // Into the box's frame: local x along facing, local y to its left, z up from the box's centre.
  const float px = ray.origin.x() - solid.centre.x(), py = ray.origin.y() - solid.centre.y();
  const Eigen::Vector3f o(solid.cos_facing * px + solid.sin_facing * py, -solid.sin_facing * px + solid.cos_facing * py,
                          ray.origin.z() - solid.half_extent.z());
  const Eigen::Vector3f d(solid.cos_facing * ray.direction.x() + solid.sin_facing * ray.direction.y(),
                          -solid.sin_facing * ray.direction.x() + solid.cos_facing * ray.direction.y(), ray.direction.z());
  float t_near = -kInfinity, t_far = kInfinity;
  int axis_near = 0;
  for (int axis = 0; axis < 3; ++axis) {
    if (d[axis] == 0) {
      if (std::abs(o[axis]) > solid.half_extent[axis]) return false;
      continue;
    }
    float t0 = (-solid.half_extent[axis] - o[axis]) / d[axis];
    float t1 = (solid.half_extent[axis] - o[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_near) {
      t_near = t0;
      axis_near = axis;
    }
    t_far = std::min(t_far, t1);
  }
  if (t_near > t_far || t_near <= 0 || t_near >= hit.t) return false;
  Eigen::Vector3f local_normal = Eigen::Vector3f::Zero();
  local_normal[axis_near] = d[axis_near] > 0 ? -1.f : 1.f;
  const Eigen::Vector3f normal(solid.cos_facing * local_normal.x() - solid.sin_facing * local_normal.y(),
                               solid.sin_facing * local_normal.x() + solid.cos_facing * local_normal.y(), local_normal.z());
  hit = {t_near, shade(normal), solid.material, solid.id};
  return true;
}

bool Scene::intersect(const SphereSolid& solid, const Ray& ray, SurfaceHit& hit) const {
  const Eigen::Vector3f oc = ray.origin - solid.centre;
  const float a = ray.direction.squaredNorm();
  const float b = oc.dot(ray.direction);
  const float c = oc.squaredNorm() - solid.radius * solid.radius;
  const float discriminant = b * b - a * c;
  if (discriminant < 0) return false;
  const float t = (-b - std::sqrt(discriminant)) / a;
  if (t <= 0 || t >= hit.t) return false;
  const Eigen::Vector3f normal = (oc + t * ray.direction) / solid.radius;
  hit = {t, shade(normal), solid.material, solid.id};
  return true;
}

namespace {
BoxCorners box_corners(const Eigen::Vector2f& centre, float cos_facing, float sin_facing,
                                         const Eigen::Vector2f& half, float bottom, float top) {
  BoxCorners corners;
  std::size_t next = 0;
  for (float sx : {-1.f, 1.f})
    for (float sy : {-1.f, 1.f})
      for (float z : {bottom, top}) {
        const float lx = sx * half.x(), ly = sy * half.y();
        corners[next++] = {centre.x() + cos_facing * lx - sin_facing * ly, centre.y() + sin_facing * lx + cos_facing * ly, z};
      }
  return corners;
}
}  // namespace

BoxCorners Scene::bounding_corners(const CylinderSolid& solid) const {
  return box_corners(solid.centre, 1, 0, Eigen::Vector2f::Constant(solid.radius), 0, solid.top);
}
BoxCorners Scene::bounding_corners(const BoxSolid& solid) const {
  return box_corners(solid.centre, solid.cos_facing, solid.sin_facing, solid.half_extent.head<2>(), 0,
                     2 * solid.half_extent.z());
}
BoxCorners Scene::bounding_corners(const SphereSolid& solid) const {
  return box_corners(solid.centre.head<2>(), 1, 0, Eigen::Vector2f::Constant(solid.radius),
                     solid.centre.z() - solid.radius, solid.centre.z() + solid.radius);
}

}  // namespace autocolor::sim
